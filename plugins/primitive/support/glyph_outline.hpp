#pragma once
// A glyph's outline as POV-Ray 3.7's text object uses it ("Text"): closed
// contours of straight and quadratic Bézier segments in the xy plane, the
// region they bound by the even-odd rule (POV-Ray's Inside_Glyph counts
// crossings), extruded from z = 0 to z = depth. Header-only math shared by
// the text plugin and its tests; no font code here.

#include <vermeer/math.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace vermeer::plugin_support {

/// p0 -> p1 straight (quadratic == false) or through control point c.
struct GlyphSegment {
  Vec2 p0, c, p1;
  bool quadratic = false;
  /// +1 when the solid lies to the right of the direction of travel, -1 when
  /// to the left: fixed per contour from its orientation and nesting.
  double solid_right = 1;

  Vec2 at(double s) const {
    if (!quadratic) return p0 + s * (p1 - p0);
    const double r = 1 - s;
    return r * r * p0 + 2 * s * r * c + s * s * p1;
  }
  Vec2 tangent(double s) const {
    if (!quadratic) return p1 - p0;
    return 2.0 * ((1 - s) * (c - p0) + s * (p1 - c));
  }
};

struct Glyph {
  std::vector<GlyphSegment> segments;
  Vec2 lower{kInfinity}, upper{-kInfinity};  ///< of every point, control points included
};

namespace glyph_detail {

/// Roots of a s^2 + b s + c = 0 in [0, 1], the stable form (no cancellation).
inline int unit_roots(double a, double b, double c, double roots[2]) {
  int n = 0;
  auto keep = [&](double s) {
    if (s >= 0 && s <= 1) roots[n++] = s;
  };
  const double scale = std::max({std::abs(a), std::abs(b), std::abs(c)});
  if (scale == 0) return 0;
  if (std::abs(a) <= 1e-12 * scale) {
    if (b != 0) keep(-c / b);
    return n;
  }
  const double disc = b * b - 4 * a * c;
  if (disc < 0) return 0;
  const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
  double r0 = q / a, r1 = q != 0 ? c / q : r0;
  if (r0 > r1) std::swap(r0, r1);
  keep(r0);
  if (r1 != r0) keep(r1);
  return n;
}

/// Crossings of the half-line from (x, y) towards +x with the y-monotone
/// piece of `seg` between parameters s0 and s1; half-open in y, so a
/// crossing exactly at a piece's end is counted once.
inline int crossings_monotone(const GlyphSegment& seg, double s0, double s1, double x, double y) {
  const Vec2 a = seg.at(s0), b = seg.at(s1);
  const double lo = std::min(a.y, b.y), hi = std::max(a.y, b.y);
  if (!(y >= lo && y < hi)) return 0;
  double s;
  if (!seg.quadratic) {
    s = (y - seg.p0.y) / (seg.p1.y - seg.p0.y);
  } else {
    // Solve y(s) = y on [s0, s1] by bisection safeguarded Newton: the piece is monotone.
    double l = s0, h = s1;
    const bool rising = b.y > a.y;
    s = 0.5 * (l + h);
    for (int i = 0; i < 60; ++i) {
      const double f = seg.at(s).y - y;
      if ((f < 0) == rising) l = s;
      else h = s;
      const double d = seg.tangent(s).y;
      double next = d != 0 ? s - f / d : 0.5 * (l + h);
      if (!(next > l && next < h)) next = 0.5 * (l + h);
      if (std::abs(next - s) <= 1e-15) { s = next; break; }
      s = next;
    }
  }
  return seg.at(s).x > x ? 1 : 0;
}

}  // namespace glyph_detail

/// Whether (x, y) is inside the glyph: an odd number of contour crossings to
/// its right (POV-Ray 3.7's Inside_Glyph rule).
inline bool inside_glyph(const Glyph& g, double x, double y) {
  if (x < g.lower.x || x > g.upper.x || y < g.lower.y || y > g.upper.y) return false;
  int crossings = 0;
  for (const GlyphSegment& seg : g.segments) {
    if (!seg.quadratic) {
      crossings += glyph_detail::crossings_monotone(seg, 0, 1, x, y);
      continue;
    }
    if (y < std::min({seg.p0.y, seg.c.y, seg.p1.y}) || y > std::max({seg.p0.y, seg.c.y, seg.p1.y})) continue;
    // Split at the extremum of y(s) so each piece is monotone.
    const double den = seg.p0.y - 2 * seg.c.y + seg.p1.y;
    const double s_ext = den != 0 ? (seg.p0.y - seg.c.y) / den : -1;
    if (s_ext > 0 && s_ext < 1) {
      crossings += glyph_detail::crossings_monotone(seg, 0, s_ext, x, y);
      crossings += glyph_detail::crossings_monotone(seg, s_ext, 1, x, y);
    } else {
      crossings += glyph_detail::crossings_monotone(seg, 0, 1, x, y);
    }
  }
  return (crossings & 1) != 0;
}

/// Where the 2D line o + t d crosses the segment: parameters s in [0, 1]
/// and the line's t at each. Returns the count (at most 2).
inline int cross_segment(const GlyphSegment& seg, const Vec2& o, const Vec2& d, double s_out[2], double t_out[2]) {
  // cross(B(s) - o, d) = 0 is quadratic in s for a quadratic segment.
  auto cross = [](const Vec2& a, const Vec2& b) { return a.x * b.y - a.y * b.x; };
  double roots[2];
  int n;
  if (!seg.quadratic) {
    const double a = cross(seg.p1 - seg.p0, d), c = cross(seg.p0 - o, d);
    if (a == 0) return 0;  // parallel: the line runs along the side, which it cannot hit from inside the plane
    roots[0] = -c / a;
    n = roots[0] >= 0 && roots[0] <= 1 ? 1 : 0;
  } else {
    const Vec2 A = seg.p0 - 2.0 * seg.c + seg.p1, B = 2.0 * (seg.c - seg.p0), Cc = seg.p0 - o;
    n = glyph_detail::unit_roots(cross(A, d), cross(B, d), cross(Cc, d), roots);
  }
  const double dd = glm::dot(d, d);
  for (int i = 0; i < n; ++i) {
    s_out[i] = roots[i];
    t_out[i] = glm::dot(seg.at(roots[i]) - o, d) / dd;
  }
  return n;
}

}  // namespace vermeer::plugin_support
