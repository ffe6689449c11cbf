#pragma once
// POV-Ray 3.7's antialiasing method 2, adaptive recursive supersampling
// (documentation "Anti-Aliasing Options"; TraceTask::SubdivideOnePixel):
// every pixel corner is traced once; a pixel whose four corners all lie
// within the threshold of each other is their average; otherwise it is
// split into four quarters, tracing the midpoints of its edges and its
// centre, and each quarter is treated the same way, up to depth - 1
// levels (+R). Samples inside a pixel are shared between its quarters, not
// with its neighbours. New samples are jittered by jitter / (2^depth + 1)
// of a pixel.

#include "antialiasing.hpp"

#include <optional>
#include <vector>

namespace vermeer {

/// A sample and its colour as the threshold test sees it (encoded once).
struct SubdivisionSample {
  TraceResult value;
  AntialiasColour encoded;
};

/// One pixel's subdivision. `trace(fx, fy, index)` traces film position
/// (fx, fy) in pixels and returns a Sample; `index` (from 1) numbers the
/// pixel's new samples for the deterministic sampler.
template <class Trace>
class PixelSubdivision {
 public:
  using Sample = SubdivisionSample;

  /// `buffer` is scratch space the caller keeps (one per thread), so that
  /// a pixel allocates nothing.
  PixelSubdivision(int depth, double threshold, Trace& trace, std::vector<std::optional<Sample>>& buffer)
      : depth_(depth), size_((1 << depth) + 1), threshold_(threshold), trace_(trace), buffer_(buffer) {
    buffer_.assign(static_cast<size_t>(size_) * static_cast<size_t>(size_), std::nullopt);
  }

  /// Pixel (x, y) from its corners: upper-left, upper-right, lower-left, lower-right.
  TraceResult run(int x, int y, const Sample& ul, const Sample& ur, const Sample& ll, const Sample& lr) {
    const int n = size_ - 1;
    at(0, 0) = ul;
    at(n, 0) = ur;
    at(0, n) = ll;
    at(n, n) = lr;
    return subdivide(x + 0.5, y + 0.5, 0.5, 0, 0, n, depth_ - 1);
  }

 private:
  std::optional<Sample>& at(int bx, int by) {
    return buffer_[static_cast<size_t>(by) * static_cast<size_t>(size_) + static_cast<size_t>(bx)];
  }

  void sample(int bx, int by, double fx, double fy) {
    std::optional<Sample>& slot = at(bx, by);
    if (!slot) slot = trace_(fx, fy, static_cast<uint32_t>(1 + by * size_ + bx));
  }

  TraceResult subdivide(double cx, double cy, double d, int bx, int by, int step, int level) {
    const Sample &a = *at(bx, by), &b = *at(bx + step, by), &c = *at(bx, by + step), &e = *at(bx + step, by + step);
    auto differs = [&](const Sample& p, const Sample& q) {
      return antialias_distance(p.encoded, q.encoded) >= threshold_;
    };
    if (level > 0 && (differs(a, c) || differs(a, b) || differs(a, e) || differs(c, b) || differs(c, e) ||
                      differs(b, e))) {
      const int half = step / 2;
      // POV-Ray's order: left, top, right, bottom edge midpoints, then the centre.
      sample(bx, by + half, cx - d, cy);
      sample(bx + half, by, cx, cy - d);
      sample(bx + step, by + half, cx + d, cy);
      sample(bx + half, by + step, cx, cy + d);
      sample(bx + half, by + half, cx, cy);
      const double d2 = d / 2;
      const TraceResult q0 = subdivide(cx - d2, cy - d2, d2, bx, by, half, level - 1);
      const TraceResult q1 = subdivide(cx - d2, cy + d2, d2, bx, by + half, half, level - 1);
      const TraceResult q2 = subdivide(cx + d2, cy - d2, d2, bx + half, by, half, level - 1);
      const TraceResult q3 = subdivide(cx + d2, cy + d2, d2, bx + half, by + half, half, level - 1);
      return average(q0, q1, q2, q3);
    }
    return average(a.value, b.value, c.value, e.value);
  }

  static TraceResult average(const TraceResult& p, const TraceResult& q, const TraceResult& r, const TraceResult& s) {
    TraceResult m;
    m.color = (p.color + q.color + r.color + s.color) / 4.0;
    m.transmit = (p.transmit + q.transmit + r.transmit + s.transmit) / 4.0;
    return m;
  }

  int depth_, size_;
  double threshold_;
  Trace& trace_;
  std::vector<std::optional<Sample>>& buffer_;
};

}  // namespace vermeer
