#pragma once
// A primitive's candidate hits along one ray, kept sorted by t, so that
// intersect() takes the first and all_hits() hands over all of them in
// order (primitive.hpp). Fixed capacity: the callers run inside Embree
// callbacks, where nothing may allocate.

#include <vermeer/primitive.hpp>

namespace vermeer::plugin_support {

template <int Capacity>
class HitList {
 public:
  /// Inserts in t order; a hit beyond the capacity replaces the last one
  /// if it is nearer (the nearest Capacity hits are kept).
  void insert(const SurfaceHit& hit, bool entering) {
    int i;
    if (count_ < Capacity) i = count_++;
    else if (hit.t < hits_[Capacity - 1].t) i = Capacity - 1;
    else return;
    while (i > 0 && hits_[i - 1].t > hit.t) {
      hits_[i] = hits_[i - 1];
      entering_[i] = entering_[i - 1];
      --i;
    }
    hits_[i] = hit;
    entering_[i] = entering;
  }
  int size() const { return count_; }
  const SurfaceHit& operator[](int i) const { return hits_[i]; }
  bool entering(int i) const { return entering_[i]; }

  /// Drops the nearest hit.
  void pop_front() {
    for (int i = 1; i < count_; ++i) {
      hits_[i - 1] = hits_[i];
      entering_[i - 1] = entering_[i];
    }
    if (count_ > 0) --count_;
  }

  bool first(SurfaceHit& out) const {
    if (count_ == 0) return false;
    out = hits_[0];
    return true;
  }
  void emit(HitSink& sink) const {
    for (int i = 0; i < count_; ++i)
      if (!sink.add(hits_[i], entering_[i])) return;
  }

 private:
  SurfaceHit hits_[Capacity];
  bool entering_[Capacity] = {};
  int count_ = 0;
};

}  // namespace vermeer::plugin_support
