/// @plugin cylinder
/// A finite cylinder (POV-Ray 3.7 documentation, "Cylinder"):
/// `cylinder { <base>, <cap>, radius [open] }`.
///
/// | parameter | type   | placement    | default  | meaning                          |
/// |-----------|--------|--------------|----------|----------------------------------|
/// | base      | vector | positional 1 | required | centre of one end                |
/// | cap       | vector | positional 2 | required | centre of the other end          |
/// | radius    | float  | positional 3 | required | radius                           |
/// | open      | bool   | named        | off      | no end caps (inside is unchanged)|
///
/// The math is in support/cone_surface.hpp (a cone with equal radii).
/// Coincident end points are an error, as in POV-Ray.
#include "support/cone_surface.hpp"

#include <vermeer/plugin.hpp>

namespace {

using namespace vermeer;
using plugin_support::ConeSurface;
using plugin_support::ConeSurfacePrimitive;

ConeSurface make(const ParameterMap& p) {
  const Vec3 base = p.get_vector("base"), cap = p.get_vector("cap");
  const double r = p.get_float("radius");
  ConeSurface::check(p, base, cap, "base", r, "radius", r, "radius");
  return ConeSurface(base, r, cap, r, p.get_bool("open"));
}

using Cylinder = ConeSurfacePrimitive<make>;

const vm_param_decl kParams[] = {
    required("base", VM_PARAM_VECTOR, "centre of one end", Positional),
    required("cap", VM_PARAM_VECTOR, "centre of the other end", Positional),
    required("radius", VM_PARAM_FLOAT, "radius", Positional),
    flag("open", "no end caps: a tube (the inside test is unchanged)"),
};

}  // namespace

VERMEER_PRIMITIVE_PLUGIN(Cylinder, "cylinder", "a finite cylinder between two end points", kParams)
