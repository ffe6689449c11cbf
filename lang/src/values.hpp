#pragma once
// Runtime values of the scene language: floats, vectors of 2 to 5
// components, colours (rgbft), strings, and declared things stored as
// description data and copied on use (POV-Ray 3.7 documentation,
// "#declare and #local Directives": an identifier names a copy).

#include <vermeer/description/scene.hpp>

#include <array>
#include <string>
#include <variant>
#include <vector>

namespace vermeer::lang {

struct Vector {
  int size = 3;
  std::array<double, 5> c{};
  Vec3 vec3() const { return {c[0], c[1], c[2]}; }
};

/// A texture and whether the scene gave it (a union's texture goes to the
/// children that have none).
struct ObjectPart {
  description::Object object;
  bool textured = false;
};

/// A declared object: one primitive, or the flattened children of a union.
struct ObjectValue {
  std::vector<ObjectPart> parts;
};

struct TransformValue {
  Mat4 matrix{1.0};
};

struct PigmentValue { description::Pigment pigment; };
struct FinishValue { description::Finish finish; };
struct TextureValue { description::Texture texture; };
struct InteriorValue { description::Interior interior; };
struct ColorMapValue { std::vector<description::ColorMapEntry> map; };
struct CameraValue { description::Camera camera; };
struct LightValue { description::Light light; };

using Value = std::variant<double, Vector, Color5, std::string, PigmentValue, FinishValue, TextureValue,
                           ObjectValue, TransformValue, CameraValue, LightValue, InteriorValue,
                           ColorMapValue>;

/// "a float", "a vector", "a colour", ... for messages.
std::string type_name(const Value& v);

/// POV-Ray's promotions ("Vector Expressions", "Color Expressions"): a float
/// becomes <f,f,f> (or all five colour channels), a 3-vector an rgb colour,
/// a 4-vector rgbf, a 5-vector rgbft. Return false when no promotion fits.
bool to_float(const Value& v, double& out);
bool to_vec3(const Value& v, Vec3& out);
bool to_color(const Value& v, Color5& out);
/// A float or vector or colour as five components and its size.
bool to_components(const Value& v, Vector& out);

Color5 color_from(const Vector& v);
Vector vector_from(const Color5& c);

}  // namespace vermeer::lang
