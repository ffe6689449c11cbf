/// @plugin poly
/// A polynomial surface of order 2 to 35 (POV-Ray 3.7 documentation, "Poly,
/// Cubic and Quartic"): `poly { order, <a1, ..., am> [sturm] }` with m =
/// (order+1)(order+2)(order+3)/6 coefficients of x^i y^j z^k in POV-Ray's
/// order (by decreasing i, then j, then k; order 2: x^2, xy, xz, x, y^2, yz,
/// y, z^2, z, 1). The surface is P = 0; P < 0 is inside.
///
/// | parameter    | type        | placement    | default  | meaning                                   |
/// |--------------|-------------|--------------|----------|-------------------------------------------|
/// | order        | int         | positional 1 | required | the polynomial's order, 2 to 35           |
/// | coefficients | vector list | positional 2 | required | the m coefficients, `<a1, ..., am>`       |
/// | sturm        | bool        | named        | off      | accepted; roots are always isolated exactly |
///
/// Roots along a ray: support/algebraic_surface.hpp (origin moved near the
/// object, roots isolated and polished in double, Newton on P at the point).
#include "support/polynomial_primitive.hpp"

namespace {

using namespace vermeer;

int checked_order(const ParameterMap& p) {
  const int order = p.get_int("order");
  if (order < 2 || order > plugin_support::kMaxSurfaceOrder)
    throw ParameterError("poly order must be between 2 and " + std::to_string(plugin_support::kMaxSurfaceOrder) +
                             ", found " + std::to_string(order),
                         p.where("order"));
  return order;
}

class Poly final : public plugin_support::PolynomialPrimitive {
 public:
  explicit Poly(const ParameterMap& p) : PolynomialPrimitive(p, checked_order(p), "poly") {}
};

const vm_param_decl kParams[] = {
    required("order", VM_PARAM_INT, "the polynomial's order, 2 to 35", Positional),
    required("coefficients", VM_PARAM_VECTOR_LIST, "(order+1)(order+2)(order+3)/6 coefficients, <a1, ..., am>",
             Positional),
    flag("sturm", "accepted for POV-Ray compatibility; roots are always isolated exactly"),
};

}  // namespace

VERMEER_PRIMITIVE_PLUGIN(Poly, "poly", "a polynomial surface of order 2 to 35", kParams)
