/// @plugin cubic
/// `cubic { <a1, ..., a20> [sturm] }`: `poly { 3, <...> }` (POV-Ray 3.7
/// documentation, "Poly, Cubic and Quartic"), the 20 coefficients of
/// x^i y^j z^k (i + j + k <= 3) by decreasing i, then j, then k. The
/// surface is P = 0; P < 0 is inside.
///
/// | parameter    | type        | placement    | default  | meaning                                   |
/// |--------------|-------------|--------------|----------|-------------------------------------------|
/// | coefficients | vector list | positional 1 | required | the 20 coefficients, `<a1, ..., a20>`       |
/// | sturm        | bool        | named        | off      | accepted; roots are always isolated exactly |
///
/// Roots along a ray: support/algebraic_surface.hpp.
#include "support/polynomial_primitive.hpp"

namespace {

using namespace vermeer;

class Cubic final : public plugin_support::PolynomialPrimitive {
 public:
  explicit Cubic(const ParameterMap& p) : PolynomialPrimitive(p, 3, "cubic") {}
};

const vm_param_decl kParams[] = {
    required("coefficients", VM_PARAM_VECTOR_LIST, "the 20 coefficients, <a1, ..., a20>", Positional),
    flag("sturm", "accepted for POV-Ray compatibility; roots are always isolated exactly"),
};

}  // namespace

VERMEER_PRIMITIVE_PLUGIN(Cubic, "cubic", "a polynomial surface of order 3", kParams)
