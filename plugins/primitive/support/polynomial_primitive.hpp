#pragma once
// The primitive behind `poly`, `cubic` and `quartic` (POV-Ray 3.7
// documentation, "Poly, Cubic and Quartic"): one AlgebraicSurface, read
// from a coefficient list in POV-Ray's order (algebraic_surface.hpp).
// Unbounded, as POV-Ray treats it (scenes bound it with bounded_by,
// clipped_by or CSG). Normal: the gradient. Inside: P(p) < 0 (POV-Ray's
// Inside_Poly also counts P < 1e-4 as inside, a tolerance in the surface's
// own units that we do not copy).
#include "algebraic_surface.hpp"
#include "hit_list.hpp"

#include <vermeer/plugin.hpp>

#include <string>
#include <vector>

namespace vermeer::plugin_support {

class PolynomialPrimitive : public Primitive {
 public:
  /// Reads `coefficients` (a list of floats, <f, f, f> each) for `order`.
  PolynomialPrimitive(const ParameterMap& p, int order, const char* keyword) {
    (void)p.get_bool("sturm");
    const VectorList& list = p.get_vector_list("coefficients");
    const std::size_t expected = static_cast<std::size_t>(polynomial_term_count(order));
    if (list.size() != expected)
      throw ParameterError(std::string(keyword) + " of order " + std::to_string(order) + " takes " +
                               std::to_string(expected) + " coefficients, found " + std::to_string(list.size()),
                           p.where("coefficients"));
    std::vector<double> c;
    c.reserve(expected);
    for (const Vec3& v : list) {
      if (!std::isfinite(v.x)) throw ParameterError("coefficients must be finite", p.where("coefficients"));
      c.push_back(v.x);
    }
    // Only the constant term: no surface, only an inside or an outside
    // (POV-Ray renders it so, without a word).
    bool only_constant = true;
    for (std::size_t i = 0; i + 1 < c.size(); ++i) only_constant = only_constant && c[i] == 0;
    if (only_constant)
      p.warn(std::string(keyword) + " has no terms in x, y or z: it has no surface", p.where("coefficients"));
    surface_ = AlgebraicSurface(order, std::move(c));
  }

  Bounds3 bounds() const override { return Bounds3::infinite(); }

  bool intersect(const Ray& ray, double t_min, double t_max, SurfaceHit& hit) const noexcept override {
    HitList<kMaxSurfaceOrder> hits;
    surface_.crossings(ray, t_min, t_max, hits);
    return hits.first(hit);
  }
  void all_hits(const Ray& ray, double t_min, double t_max, HitSink& sink) const noexcept override {
    HitList<kMaxSurfaceOrder> hits;
    surface_.crossings(ray, t_min, t_max, hits);
    hits.emit(sink);
  }
  bool inside(const Vec3& p) const noexcept override { return surface_.inside(p); }

  const AlgebraicSurface& surface() const { return surface_; }

 private:
  AlgebraicSurface surface_;
};

}  // namespace vermeer::plugin_support
