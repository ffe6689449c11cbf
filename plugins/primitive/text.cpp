/// @plugin text
/// Extruded TrueType text (POV-Ray 3.7 documentation, "Text"):
/// `text { ttf "font.ttf" "string" thickness, <offset> }`.
///
/// | parameter | type   | placement    | default  | meaning                                              |
/// |-----------|--------|--------------|----------|------------------------------------------------------|
/// | ttf       | file   | named        | required | the TrueType font, found as #include files are       |
/// | internal  | int    | named        | (ttf)    | POV-Ray's built-in font N instead of ttf             |
/// | string    | string | positional 1 | required | the text                                             |
/// | thickness | float  | positional 2 | required | extrusion depth along +z                             |
/// | offset    | vector | positional 3 | <0,0,0>  | added to the position of each following character   |
///
/// The font is read with FreeType (Debian libfreetype-dev) in font units, so
/// the outlines are the file's own points; one em is one unit. Layout is
/// POV-Ray's (truetype.cpp, ProcessNewTTF): the first glyph's left edge is
/// at x = 0, each next glyph follows at the previous advance width plus the
/// font's kerning for the pair (the `kern` table, clamped to one em) plus
/// `offset`'s x and y. Every glyph is the even-odd region of its contours
/// (POV-Ray's Inside_Glyph), extruded from z = 0 to z = thickness; the
/// text is their union. The sides are exact: a ray meets a quadratic
/// contour segment where a quadratic in the segment's parameter vanishes.
///
/// Inside: 0 <= z <= thickness and (x, y) inside some glyph.
#include "support/glyph_outline.hpp"
#include "support/hit_list.hpp"

#include <vermeer/float_error.hpp>
#include <vermeer/plugin.hpp>

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_OUTLINE_H

#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace {

using namespace vermeer;
using plugin_support::Glyph;
using plugin_support::GlyphSegment;

/// Decoded UTF-8 (POV-Ray 3.7 reads strings as its charset says; ASCII is
/// the same in every charset, and UTF-8 covers the rest).
std::vector<char32_t> code_points(const std::string& s) {
  std::vector<char32_t> out;
  for (std::size_t i = 0; i < s.size();) {
    const auto b = static_cast<unsigned char>(s[i]);
    int n = b < 0x80 ? 0 : (b >> 5) == 6 ? 1 : (b >> 4) == 14 ? 2 : (b >> 3) == 30 ? 3 : -1;
    if (n < 0 || i + static_cast<std::size_t>(n) >= s.size()) {
      out.push_back(b);  // not UTF-8: the byte itself, as POV-Ray's ASCII charset takes it
      ++i;
      continue;
    }
    char32_t c = n == 0 ? b : b & (0x3f >> n);
    bool ok = true;
    for (int k = 1; k <= n; ++k) {
      const auto cont = static_cast<unsigned char>(s[i + static_cast<std::size_t>(k)]);
      if ((cont >> 6) != 2) { ok = false; break; }
      c = (c << 6) | (cont & 0x3f);
    }
    if (!ok) { out.push_back(b); ++i; continue; }
    out.push_back(c);
    i += static_cast<std::size_t>(n) + 1;
  }
  return out;
}

/// Collects an FT_Outline's contours as segments, in em units, shifted.
struct OutlineSink {
  std::vector<std::vector<GlyphSegment>> contours;
  Vec2 pen{0};
  double scale = 1;
  Vec2 shift{0};

  Vec2 point(const FT_Vector* v) const { return Vec2{static_cast<double>(v->x), static_cast<double>(v->y)} * scale + shift; }

  static int move_to(const FT_Vector* to, void* user) {
    auto* self = static_cast<OutlineSink*>(user);
    self->contours.emplace_back();
    self->pen = self->point(to);
    return 0;
  }
  static int line_to(const FT_Vector* to, void* user) {
    auto* self = static_cast<OutlineSink*>(user);
    const Vec2 p = self->point(to);
    if (p != self->pen && !self->contours.empty()) self->contours.back().push_back({self->pen, self->pen, p, false});
    self->pen = p;
    return 0;
  }
  static int conic_to(const FT_Vector* control, const FT_Vector* to, void* user) {
    auto* self = static_cast<OutlineSink*>(user);
    const Vec2 c = self->point(control), p = self->point(to);
    if (!self->contours.empty()) self->contours.back().push_back({self->pen, c, p, true});
    self->pen = p;
    return 0;
  }
  static int cubic_to(const FT_Vector* c1, const FT_Vector* c2, const FT_Vector* to, void* user) {
    // PostScript outlines (not POV-Ray's TrueType): each cubic as eight quadratics.
    auto* self = static_cast<OutlineSink*>(user);
    const Vec2 p0 = self->pen, a = self->point(c1), b = self->point(c2), p3 = self->point(to);
    auto cubic = [&](double s) {
      const double r = 1 - s;
      return r * r * r * p0 + 3 * r * r * s * a + 3 * r * s * s * b + s * s * s * p3;
    };
    auto slope = [&](double s) {
      const double r = 1 - s;
      return 3 * r * r * (a - p0) + 6 * r * s * (b - a) + 3 * s * s * (p3 - b);
    };
    constexpr int kPieces = 8;
    for (int k = 0; k < kPieces; ++k) {
      const double s0 = static_cast<double>(k) / kPieces, s1 = static_cast<double>(k + 1) / kPieces;
      const Vec2 q0 = cubic(s0), q1 = cubic(s1);
      // Control point where the end tangents meet (the midpoint if they are parallel).
      const Vec2 d0 = slope(s0), d1 = slope(s1);
      const double den = d0.x * d1.y - d0.y * d1.x;
      Vec2 c = 0.5 * (q0 + q1);
      if (std::abs(den) > 1e-12 * glm::length(d0) * glm::length(d1)) {
        const double u = ((q1.x - q0.x) * d1.y - (q1.y - q0.y) * d1.x) / den;
        c = q0 + u * d0;
      }
      if (!self->contours.empty()) self->contours.back().push_back({q0, c, q1, true});
    }
    self->pen = p3;
    return 0;
  }
};

double signed_area(const std::vector<GlyphSegment>& contour) {
  // Green's theorem; a quadratic segment adds 2/3 of its control triangle to its chord.
  auto cross = [](const Vec2& a, const Vec2& b) { return a.x * b.y - a.y * b.x; };
  double area = 0;
  for (const auto& s : contour) {
    area += 0.5 * cross(s.p0, s.p1);
    if (s.quadratic) area += cross(s.c - s.p0, s.p1 - s.p0) / 3.0;
  }
  return area;
}

/// Fills `glyph` from the contours, with each segment's solid side: a
/// contour inside an even number of others bounds solid, an odd one a hole
/// (the even-odd rule), and its orientation says which side that is.
void add_contours(Glyph& glyph, const std::vector<std::vector<GlyphSegment>>& contours) {
  std::vector<Glyph> single(contours.size());
  for (std::size_t i = 0; i < contours.size(); ++i) {
    single[i].segments = contours[i];
    for (const auto& s : contours[i]) {
      for (const Vec2& p : {s.p0, s.c, s.p1}) {
        single[i].lower = glm::min(single[i].lower, p);
        single[i].upper = glm::max(single[i].upper, p);
      }
    }
  }
  for (std::size_t i = 0; i < contours.size(); ++i) {
    if (contours[i].empty()) continue;
    int depth = 0;
    const Vec2 probe = contours[i].front().at(0.5);
    for (std::size_t j = 0; j < contours.size(); ++j)
      if (j != i && plugin_support::inside_glyph(single[j], probe.x, probe.y)) ++depth;
    const bool outer = depth % 2 == 0;
    const double solid_right = (signed_area(contours[i]) > 0 ? -1.0 : 1.0) * (outer ? 1.0 : -1.0);
    for (GlyphSegment s : contours[i]) {
      s.solid_right = solid_right;
      glyph.segments.push_back(s);
    }
    glyph.lower = glm::min(glyph.lower, single[i].lower);
    glyph.upper = glm::max(glyph.upper, single[i].upper);
  }
}

class FreeTypeLibrary {
 public:
  FreeTypeLibrary() {
    if (FT_Init_FreeType(&library_)) throw std::runtime_error("cannot start FreeType");
  }
  ~FreeTypeLibrary() { FT_Done_FreeType(library_); }
  FreeTypeLibrary(const FreeTypeLibrary&) = delete;
  FreeTypeLibrary& operator=(const FreeTypeLibrary&) = delete;
  FT_Library get() const { return library_; }

 private:
  FT_Library library_ = nullptr;
};

class FontFace {
 public:
  FontFace(FT_Library library, const std::string& path) {
    if (FT_New_Face(library, path.c_str(), 0, &face_)) face_ = nullptr;
  }
  ~FontFace() {
    if (face_) FT_Done_Face(face_);
  }
  FontFace(const FontFace&) = delete;
  FontFace& operator=(const FontFace&) = delete;
  FT_Face get() const { return face_; }

 private:
  FT_Face face_ = nullptr;
};

class Text final : public Primitive {
 public:
  explicit Text(const ParameterMap& p)
      : depth_(p.get_float("thickness")) {
    // `internal N`: POV-Ray's built-in fonts (fileinputoutput.cpp: 1 timrom,
    // 2 cyrvetic, 3 crystal, any other povlogo), read from the copies in
    // Debian's povray-includes.
    const int internal = p.get_int("internal");
    std::string font;
    if (p.given("ttf")) {
      font = p.get_file("ttf");
    } else if (p.given("internal")) {
      const char* names[] = {"povlogo", "timrom", "cyrvetic", "crystal"};
      font = std::string("/usr/share/povray-3.7/include/") + names[internal >= 1 && internal <= 3 ? internal : 0] + ".ttf";
    } else {
      throw ParameterError("text needs a font: ttf \"file.ttf\" or internal N", p.owner());
    }
    const std::string text = p.get_string("string");
    const Vec3 offset = p.get_vector("offset");
    if (!std::isfinite(depth_)) throw ParameterError("text thickness must be finite", p.where("thickness"));
    z_lo_ = std::min(0.0, depth_);
    z_hi_ = std::max(0.0, depth_);

    FreeTypeLibrary library;
    FontFace face(library.get(), font);
    if (!face.get()) throw ParameterError("cannot read font '" + font + "' (FreeType reads TrueType and OpenType)", p.where("ttf"));
    FT_Face f = face.get();
    if (!FT_IS_SCALABLE(f) || f->units_per_EM == 0)
      throw ParameterError("font '" + font + "' has no outlines", p.where("ttf"));
    const double em = 1.0 / f->units_per_EM;

    // Layout as POV-Ray's ProcessNewTTF: font units throughout, then em units.
    double pen_x = 0, pen_y = 0;
    FT_UInt previous = 0;
    bool first = true;
    for (char32_t c : code_points(text)) {
      const FT_UInt index = FT_Get_Char_Index(f, static_cast<FT_ULong>(c));
      if (FT_Load_Glyph(f, index, FT_LOAD_NO_SCALE | FT_LOAD_NO_HINTING | FT_LOAD_NO_BITMAP))
        throw ParameterError("cannot load the glyph for character " + std::to_string(static_cast<unsigned long>(c)) +
                                 " from font '" + font + "'",
                             p.where("string"));
      const FT_GlyphSlot slot = f->glyph;
      FT_BBox box{0, 0, 0, 0};
      if (slot->format == FT_GLYPH_FORMAT_OUTLINE && slot->outline.n_points > 0) FT_Outline_Get_CBox(&slot->outline, &box);
      const double x_min = static_cast<double>(box.xMin);
      const double advance = static_cast<double>(slot->metrics.horiAdvance);
      const double lsb = static_cast<double>(slot->metrics.horiBearingX);
      double shift_x, shift_y;
      if (first) {
        // The first glyph starts at the origin; the next follows its advance less its left bearing.
        shift_x = -x_min * em;
        shift_y = 0;
        pen_x = (advance - lsb) * em;
        first = false;
      } else {
        double kern = 0;
        if (FT_HAS_KERNING(f)) {
          FT_Vector delta{0, 0};
          if (!FT_Get_Kerning(f, previous, index, FT_KERNING_UNSCALED, &delta))
            kern = std::max(static_cast<double>(delta.x), -static_cast<double>(f->units_per_EM));
        }
        shift_x = pen_x + (lsb - x_min + kern) * em;
        shift_y = pen_y;
        pen_x += (advance + kern) * em;
      }
      pen_x += offset.x;
      pen_y += offset.y;
      previous = index;

      if (slot->format != FT_GLYPH_FORMAT_OUTLINE || slot->outline.n_contours == 0) continue;
      OutlineSink sink;
      sink.scale = em;
      sink.shift = Vec2{shift_x, shift_y};
      FT_Outline_Funcs funcs{};
      funcs.move_to = &OutlineSink::move_to;
      funcs.line_to = &OutlineSink::line_to;
      funcs.conic_to = &OutlineSink::conic_to;
      funcs.cubic_to = &OutlineSink::cubic_to;
      if (FT_Outline_Decompose(&slot->outline, &funcs, &sink))
        throw ParameterError("cannot read the outline of character " + std::to_string(static_cast<unsigned long>(c)) +
                                 " in font '" + font + "'",
                             p.where("string"));
      Glyph g;
      add_contours(g, sink.contours);
      if (!g.segments.empty()) glyphs_.push_back(std::move(g));
    }
    for (const Glyph& g : glyphs_) {
      bounds_.extend(Vec3{g.lower, z_lo_});
      bounds_.extend(Vec3{g.upper, z_hi_});
    }
    extent_ = bounds_.empty() ? 0.0 : std::max(glm::length(glm::abs(bounds_.lower)), glm::length(glm::abs(bounds_.upper)));
  }

  Bounds3 bounds() const override {
    if (bounds_.empty()) return bounds_;
    const Vec3 pad{gamma_bound(8) * extent_};
    return {bounds_.lower - pad, bounds_.upper + pad};
  }

  bool intersect(const Ray& ray, double t_min, double t_max, SurfaceHit& hit) const noexcept override {
    Nearest nearest(hit);
    walk(ray, t_min, t_max, nearest);
    return nearest.found;
  }
  void all_hits(const Ray& ray, double t_min, double t_max, HitSink& sink) const noexcept override {
    All all;
    walk(ray, t_min, t_max, all);
    all.hits.emit(sink);
  }

  bool inside(const Vec3& p) const noexcept override {
    if (!(p.z >= z_lo_ && p.z <= z_hi_)) return false;
    for (const Glyph& g : glyphs_)
      if (plugin_support::inside_glyph(g, p.x, p.y)) return true;
    return false;
  }

 private:
  struct Nearest {
    SurfaceHit& best;
    bool found = false;
    explicit Nearest(SurfaceHit& h) : best(h) {}
    void add(const SurfaceHit& h, bool) {
      if (!found || h.t < best.t) { best = h; found = true; }
    }
  };
  struct All {
    // A ray along a line of text may cross many sides; the nearest are kept.
    plugin_support::HitList<64> hits;
    void add(const SurfaceHit& h, bool entering) { hits.insert(h, entering); }
  };

  /// Every crossing of every glyph within (t_min, t_max), to out.add().
  template <class Out>
  void walk(const Ray& ray, double t_min, double t_max, Out& out) const noexcept {
    const Vec3& o = ray.origin;
    const Vec3& d = ray.direction;
    const double dlen = glm::length(d);
    if (!(dlen > 0)) return;
    for (const Glyph& g : glyphs_) {
      double lo = t_min, hi = t_max;
      if (!slab(o, d, Vec3{g.lower, z_lo_}, Vec3{g.upper, z_hi_}, lo, hi)) continue;
      const double scale = extent_ + glm::length(o);
      // Caps.
      if (d.z != 0) {
        for (int cap = 0; cap < 2; ++cap) {
          const double z = cap == 0 ? z_lo_ : z_hi_;
          const double t = (z - o.z) / d.z;
          const double t_error = gamma_bound(4) * (std::abs(z) + std::abs(o.z)) / std::abs(d.z) + gamma_bound(2) * std::abs(t);
          if (!(t > t_min + t_error && t < t_max)) continue;
          const Vec2 xy{o.x + t * d.x, o.y + t * d.y};
          if (!plugin_support::inside_glyph(g, xy.x, xy.y)) continue;
          SurfaceHit h;
          h.t = t;
          h.point = Vec3{xy, z};
          h.point_error = Vec3{gamma_bound(6) * (std::abs(xy.x) + std::abs(o.x)) + gamma_bound(4) * std::abs(t * d.x),
                               gamma_bound(6) * (std::abs(xy.y) + std::abs(o.y)) + gamma_bound(4) * std::abs(t * d.y), 0};
          h.normal = Vec3{0, 0, cap == 0 ? -1.0 : 1.0};
          out.add(h, glm::dot(h.normal, d) < 0);
        }
      }
      // Sides.
      const Vec2 o2{o.x, o.y}, d2{d.x, d.y};
      const double d2len = glm::length(d2);
      if (!(d2len > 0)) continue;
      for (const GlyphSegment& seg : g.segments) {
        double s[2], t[2];
        const int n = plugin_support::cross_segment(seg, o2, d2, s, t);
        for (int i = 0; i < n; ++i) {
          // The crossing's rounding: the curve's and the ray's points, over the
          // ray's speed in the plane.
          const double t_error = gamma_bound(24) * (scale + std::abs(t[i]) * dlen) / d2len;
          if (!(t[i] > t_min + t_error && t[i] < t_max)) continue;
          const double z = o.z + t[i] * d.z;
          if (!(z >= z_lo_ && z <= z_hi_)) continue;
          const Vec2 p2 = seg.at(s[i]);
          const Vec2 tangent = seg.tangent(s[i]);
          SurfaceHit h;
          h.t = t[i];
          h.point = Vec3{p2, z};
          const double e = gamma_bound(24) * (scale + std::abs(t[i]) * dlen);
          h.point_error = Vec3{e, e, gamma_bound(4) * (std::abs(o.z) + std::abs(t[i] * d.z)) + e * std::abs(d.z) / d2len};
          // Out of the solid: to the left of travel when the solid is on the right.
          h.normal = Vec3{-seg.solid_right * tangent.y, seg.solid_right * tangent.x, 0};
          if (!(glm::dot(h.normal, h.normal) > 0)) continue;
          out.add(h, glm::dot(h.normal, d) < 0);
        }
      }
    }
  }

  static bool slab(const Vec3& o, const Vec3& d, const Vec3& lo_corner, const Vec3& hi_corner, double& t0,
                   double& t1) noexcept {
    for (int a = 0; a < 3; ++a) {
      const double pad = gamma_bound(8) * (std::abs(lo_corner[a]) + std::abs(hi_corner[a]) + std::abs(o[a]));
      if (d[a] == 0) {
        if (o[a] < lo_corner[a] - pad || o[a] > hi_corner[a] + pad) return false;
        continue;
      }
      double a0 = (lo_corner[a] - pad - o[a]) / d[a], a1 = (hi_corner[a] + pad - o[a]) / d[a];
      if (a0 > a1) std::swap(a0, a1);
      t0 = std::max(t0, a0 - std::abs(a0) * gamma_bound(3));
      t1 = std::min(t1, a1 + std::abs(a1) * gamma_bound(3));
      if (t0 > t1) return false;
    }
    return true;
  }

  std::vector<Glyph> glyphs_;
  double depth_;
  double z_lo_ = 0, z_hi_ = 0;
  Bounds3 bounds_;
  double extent_ = 0;
};

const vm_param_decl kParams[] = {
    required("string", VM_PARAM_STRING, "the text", Positional),
    required("thickness", VM_PARAM_FLOAT, "extrusion depth along +z", Positional),
    with_default("offset", Vec3{0, 0, 0}, "added to the position of each following character", Positional),
    // Required; the default string is the extension tried when the name has none.
    vm_param_decl{"ttf", VM_PARAM_FILE, 0, 0, {0, 0, 0, 0, 0}, ".ttf",
                  "the TrueType font file, found as #include files are (.ttf added if needed)"},
    with_default("internal", 0.0, "POV-Ray's built-in font N instead of ttf: 1 timrom, 2 cyrvetic, 3 crystal, else povlogo",
                 VM_PARAM_INT),
};

}  // namespace

VERMEER_PRIMITIVE_PLUGIN(Text, "text", "extruded TrueType text (FreeType)", kParams)
