#pragma once
// A HitSink that keeps the first crossing and stops the search: how a
// primitive whose all_hits() walks its crossings in increasing t answers
// intersect() with the same walk.

#include <vermeer/primitive.hpp>

namespace vermeer::plugin_support {

class FirstHit final : public HitSink {
 public:
  explicit FirstHit(SurfaceHit& out) : out_(out) {}
  bool add(const SurfaceHit& hit, bool) noexcept override {
    out_ = hit;
    found_ = true;
    return false;
  }
  bool found() const { return found_; }

 private:
  SurfaceHit& out_;
  bool found_ = false;
};

}  // namespace vermeer::plugin_support
