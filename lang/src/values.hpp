#pragma once
// Runtime values of the scene language: floats, vectors of 2 to 5
// components, colours (rgbft), strings, and declared things stored as
// description data and copied on use (POV-Ray 3.7 documentation,
// "#declare and #local Directives": an identifier names a copy).

#include <vermeer/description/scene.hpp>

#include <array>
#include <optional>
#include <memory>
#include <string>
#include <variant>
#include <vector>

namespace vermeer::lang {

struct EItem;
namespace ast { struct Item; }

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
/// `lights`: light sources written inside it (POV-Ray 3.7, "Light
/// Sources": a light in a CSG moves with it), placed in the scene with the
/// object, its transforms applied to them.
struct ObjectValue {
  std::vector<ObjectPart> parts;
  std::vector<description::Light> lights;
};

/// A declared description value held once and shared by its copies until
/// one is changed (copy on write), so that a Value stays small: a texture
/// is 2.9 kB, and every Value (a macro parameter, a #local, an evaluated
/// item's argument) used to be as large as the largest alternative. The
/// language's copy-on-use semantics are unchanged: edit() gives the holder
/// its own copy first, and nothing else writes.
template <class T>
class CopyOnWrite {
 public:
  CopyOnWrite() : data_(std::make_shared<T>()) {}
  CopyOnWrite(T value) : data_(std::make_shared<T>(std::move(value))) {}  // NOLINT: a value converts
  const T& operator*() const { return *data_; }
  const T* operator->() const { return data_.get(); }
  operator const T&() const { return *data_; }  // NOLINT: reads as the value
  T& edit() {
    if (data_.use_count() > 1) data_ = std::make_shared<T>(*data_);
    return *data_;
  }

 private:
  std::shared_ptr<T> data_;
};

struct TransformValue {
  CopyOnWrite<Mat4> matrix{Mat4{1.0}};
};

struct PigmentValue { CopyOnWrite<description::Pigment> pigment; };
struct FinishValue { CopyOnWrite<description::Finish> finish; };
struct TextureValue { CopyOnWrite<description::Texture> texture; };
struct InteriorValue { CopyOnWrite<description::Interior> interior; };
struct ColorMapValue { std::vector<description::ColorMapEntry> map; };
struct CameraValue { CopyOnWrite<description::Camera> camera; };
struct LightValue { CopyOnWrite<description::Light> light; };

/// A block the language evaluates but the scene builders do not turn into
/// description data yet (normal, interior, media, fog, maps, ...): kept as
/// its evaluated items, copied on use and modifiable (`normal { N scale 2 }`
/// holds N's items then the new ones). Builders warn "not rendered yet"
/// where one is used.
struct BlockValue {
  std::string keyword;
  SourceLocation where;
  std::shared_ptr<const EItem> block;
};

/// `function [(params)] { body }` (POV-Ray 3.7 documentation, "User-Defined
/// Functions"): the body is kept unevaluated and run with the parameters
/// bound, by the evaluator while parsing or by a pattern later. Without a
/// parameter list the parameters are x, y, z.
struct FunctionValue {
  std::vector<std::string> params;
  std::shared_ptr<const ast::Item> body;  ///< the `function` block (its position is the function's)
  /// The body compiled where it was declared, for plugins that evaluate it
  /// while rendering (VM_PARAM_FUNCTION; function_compiler.hpp); null with
  /// the reason in compile_error when it cannot run there.
  std::shared_ptr<const Function> program;
  /// `function { pigment { ... } }`: the pigment, read by other functions
  /// as `F(x, y, z).red` (FunctionPigmentRead); program is null.
  std::shared_ptr<const description::Pigment> pigment;
  /// Why the body does not compile (held apart to keep a Value small).
  struct CompileError {
    std::string message;
    SourceLocation where;
  };
  std::shared_ptr<const CompileError> compile_error;
  const std::string& compile_message() const {
    static const std::string none;
    return compile_error ? compile_error->message : none;
  }
  const SourceLocation& compile_where() const {
    static const SourceLocation none;
    return compile_error ? compile_error->where : none;
  }
};

/// `spline { type  t0, P0  t1, P1 ... }` ("Splines").
struct SplineValue {
  std::string type = "linear_spline";
  std::vector<std::pair<double, Vector>> points;  ///< sorted by t
  SourceLocation where;
};

/// A file opened by #fopen (its index in the evaluator's open files).
struct FileValue {
  int id = -1;
};

struct ArrayData;
/// `array[N][M] { ... }`: elements in row-major order; an element may be
/// unset. Shared until written (copy on write), so copies are cheap.
struct ArrayValue {
  std::vector<int> sizes;
  std::shared_ptr<ArrayData> data;
};

using Value = std::variant<double, Vector, Color5, std::string, PigmentValue, FinishValue, TextureValue,
                           ObjectValue, TransformValue, CameraValue, LightValue, InteriorValue, BlockValue, FunctionValue,
                           SplineValue, ArrayValue, FileValue, ColorMapValue>;

struct ArrayData {
  std::vector<std::optional<Value>> elements;
};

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
