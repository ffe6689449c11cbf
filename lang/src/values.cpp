#include "values.hpp"

namespace vermeer::lang {

std::string type_name(const Value& v) {
  struct Namer {
    std::string operator()(double) const { return "a float"; }
    std::string operator()(const Vector& x) const { return "a " + std::to_string(x.size) + "-vector"; }
    std::string operator()(const Color5&) const { return "a colour"; }
    std::string operator()(const std::string&) const { return "a string"; }
    std::string operator()(const PigmentValue&) const { return "a pigment"; }
    std::string operator()(const FinishValue&) const { return "a finish"; }
    std::string operator()(const TextureValue&) const { return "a texture"; }
    std::string operator()(const ObjectValue&) const { return "an object"; }
    std::string operator()(const TransformValue&) const { return "a transform"; }
    std::string operator()(const CameraValue&) const { return "a camera"; }
    std::string operator()(const LightValue&) const { return "a light"; }
    std::string operator()(const InteriorValue&) const { return "an interior"; }
    std::string operator()(const BlockValue& b) const { return "a '" + b.keyword + "'"; }
    std::string operator()(const FunctionValue&) const { return "a function"; }
    std::string operator()(const SplineValue&) const { return "a spline"; }
    std::string operator()(const ArrayValue&) const { return "an array"; }
    std::string operator()(const FileValue&) const { return "a file"; }
    std::string operator()(const ColorMapValue&) const { return "a colour map"; }
  };
  return std::visit(Namer{}, v);
}

bool to_float(const Value& v, double& out) {
  if (const double* f = std::get_if<double>(&v)) { out = *f; return true; }
  return false;
}

bool to_vec3(const Value& v, Vec3& out) {
  if (const double* f = std::get_if<double>(&v)) { out = Vec3(*f); return true; }
  if (const Vector* x = std::get_if<Vector>(&v)) {
    // A 2-vector gets z = 0; longer vectors are cut to three components.
    out = Vec3(x->c[0], x->c[1], x->size >= 3 ? x->c[2] : 0.0);
    return true;
  }
  return false;
}

Color5 color_from(const Vector& v) {
  Color5 c;
  c.red = v.c[0];
  c.green = v.c[1];
  c.blue = v.size >= 3 ? v.c[2] : 0.0;
  c.filter = v.size >= 4 ? v.c[3] : 0.0;
  c.transmit = v.size >= 5 ? v.c[4] : 0.0;
  return c;
}

Vector vector_from(const Color5& c) {
  Vector v;
  v.size = 5;
  v.c = {c.red, c.green, c.blue, c.filter, c.transmit};
  return v;
}

bool to_color(const Value& v, Color5& out) {
  if (const Color5* c = std::get_if<Color5>(&v)) { out = *c; return true; }
  if (const double* f = std::get_if<double>(&v)) {
    // A float promoted to a colour sets all five channels.
    out = {*f, *f, *f, *f, *f};
    return true;
  }
  if (const Vector* x = std::get_if<Vector>(&v)) { out = color_from(*x); return true; }
  return false;
}

bool to_components(const Value& v, Vector& out) {
  if (const double* f = std::get_if<double>(&v)) {
    out.size = 1;
    out.c.fill(*f);
    return true;
  }
  if (const Vector* x = std::get_if<Vector>(&v)) { out = *x; return true; }
  if (const Color5* c = std::get_if<Color5>(&v)) { out = vector_from(*c); return true; }
  return false;
}

}  // namespace vermeer::lang
