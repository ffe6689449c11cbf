/// @plugin quartic
/// `quartic { <a1, ..., a35> [sturm] }`: `poly { 4, <...> }` (POV-Ray 3.7
/// documentation, "Poly, Cubic and Quartic"), the 35 coefficients of
/// x^i y^j z^k (i + j + k <= 4) by decreasing i, then j, then k. The
/// surface is P = 0; P < 0 is inside.
///
/// | parameter    | type        | placement    | default  | meaning                                   |
/// |--------------|-------------|--------------|----------|-------------------------------------------|
/// | coefficients | vector list | positional 1 | required | the 35 coefficients, `<a1, ..., a35>`       |
/// | sturm        | bool        | named        | off      | accepted; roots are always isolated exactly |
///
/// Roots along a ray: support/algebraic_surface.hpp.
#include "support/polynomial_primitive.hpp"

namespace {

using namespace vermeer;

class Quartic final : public plugin_support::PolynomialPrimitive {
 public:
  explicit Quartic(const ParameterMap& p) : PolynomialPrimitive(p, 4, "quartic") {}
};

const vm_param_decl kParams[] = {
    required("coefficients", VM_PARAM_VECTOR_LIST, "the 35 coefficients, <a1, ..., a35>", Positional),
    flag("sturm", "accepted for POV-Ray compatibility; roots are always isolated exactly"),
};

}  // namespace

VERMEER_PRIMITIVE_PLUGIN(Quartic, "quartic", "a polynomial surface of order 4", kParams)
