#pragma once
// The interiors a ray travels in, innermost last: POV-Ray keeps this list
// on every ray (ray.cpp, "interiors") to know, at each surface, whether
// the ray enters or leaves the object and so which ratio of indices of
// refraction applies, and whether to fade light over the distance just
// travelled inside (POV-Ray 3.7 documentation, "Interior"; trace.cpp,
// ComputeRefraction).
//
// An interior is named by the index of its object. The list lives on the
// stack: a fixed capacity, far beyond what real scenes nest; a ray that
// would enter a deeper one treats that object as if it were not entered.

#include <array>
#include <cstddef>
#include <cstdint>

namespace vermeer {

class InteriorList {
 public:
  static constexpr int kCapacity = 24;

  bool empty() const { return size_ == 0; }
  int size() const { return size_; }
  int back() const { return ids_[static_cast<std::size_t>(size_ - 1)]; }
  int operator[](int i) const { return ids_[static_cast<std::size_t>(i)]; }

  bool contains(int id) const {
    for (int i = 0; i < size_; ++i)
      if (ids_[static_cast<std::size_t>(i)] == id) return true;
    return false;
  }
  /// False (and unchanged) when full.
  bool append(int id) {
    if (size_ == kCapacity) return false;
    ids_[static_cast<std::size_t>(size_++)] = id;
    return true;
  }
  /// Removes the first occurrence; false when absent.
  bool remove(int id) {
    for (int i = 0; i < size_; ++i)
      if (ids_[static_cast<std::size_t>(i)] == id) {
        for (int j = i + 1; j < size_; ++j) ids_[static_cast<std::size_t>(j - 1)] = ids_[static_cast<std::size_t>(j)];
        --size_;
        return true;
      }
    return false;
  }

 private:
  std::array<int32_t, kCapacity> ids_{};
  int size_ = 0;
};

}  // namespace vermeer
