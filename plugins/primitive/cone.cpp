/// @plugin cone
/// A finite cone or truncated cone (POV-Ray 3.7 documentation, "Cone"):
/// `cone { <base>, base_radius, <cap>, cap_radius [open] }`.
///
/// | parameter   | type   | placement    | default  | meaning                          |
/// |-------------|--------|--------------|----------|----------------------------------|
/// | base        | vector | positional 1 | required | centre of one end                |
/// | base_radius | float  | positional 2 | required | radius there (may be 0)          |
/// | cap         | vector | positional 3 | required | centre of the other end          |
/// | cap_radius  | float  | positional 4 | required | radius there (may be 0)          |
/// | open        | bool   | named        | off      | no end caps (inside is unchanged)|
///
/// The math is in support/cone_surface.hpp. Equal radii make a cylinder.
#include "support/cone_surface.hpp"

#include <vermeer/plugin.hpp>

namespace {

using namespace vermeer;
using plugin_support::ConeSurface;
using plugin_support::ConeSurfacePrimitive;

ConeSurface make(const ParameterMap& p) {
  const Vec3 base = p.get_vector("base"), cap = p.get_vector("cap");
  const double r0 = p.get_float("base_radius"), r1 = p.get_float("cap_radius");
  ConeSurface::check(p, base, cap, "base", r0, "base_radius", r1, "cap_radius");
  if (r0 == 0 && r1 == 0) throw ParameterError("a cone needs a radius other than 0 at one end", p.where("base_radius"));
  return ConeSurface(base, r0, cap, r1, p.get_bool("open"));
}

using Cone = ConeSurfacePrimitive<make>;

const vm_param_decl kParams[] = {
    required("base", VM_PARAM_VECTOR, "centre of one end", Positional),
    required("base_radius", VM_PARAM_FLOAT, "radius at the base", Positional),
    required("cap", VM_PARAM_VECTOR, "centre of the other end", Positional),
    required("cap_radius", VM_PARAM_FLOAT, "radius at the cap", Positional),
    flag("open", "no end caps (the inside test is unchanged)"),
};

}  // namespace

VERMEER_PRIMITIVE_PLUGIN(Cone, "cone", "a cone or truncated cone between two end points", kParams)
