#pragma once
// The typed parameter map a plugin is built from. Every value remembers
// where it was written; every lookup is recorded so that the loader, not
// the plugin, can report parameters nobody read (DESIGN-NOTES 4).

#include <vermeer/color.hpp>
#include <vermeer/function.hpp>
#include <vermeer/image.hpp>
#include <vermeer/math.hpp>
#include <vermeer/plugin_abi.h>
#include <vermeer/source_location.hpp>

#include <initializer_list>
#include <memory>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace vermeer {

/// A list of vectors (VM_PARAM_VECTOR_LIST: mesh2's vertex_vectors and
/// face_indices). Copies share one immutable array, so the copies of a
/// declared mesh (`object { Mesh }`, every one a copy in the language)
/// cost no memory; a change makes the copy its own first (copy on write).
class VectorList {
 public:
  VectorList() = default;
  VectorList(std::initializer_list<Vec3> values) : data_(std::make_shared<std::vector<Vec3>>(values)) {}
  explicit VectorList(std::vector<Vec3> values) : data_(std::make_shared<std::vector<Vec3>>(std::move(values))) {}

  std::size_t size() const { return data_ ? data_->size() : 0; }
  bool empty() const { return size() == 0; }
  const Vec3& operator[](std::size_t i) const { return (*data_)[i]; }
  const Vec3& front() const { return data_->front(); }
  const Vec3& back() const { return data_->back(); }
  const Vec3* begin() const { return data_ ? data_->data() : nullptr; }
  const Vec3* end() const { return data_ ? data_->data() + data_->size() : nullptr; }
  const std::vector<Vec3>& values() const {
    static const std::vector<Vec3> none;
    return data_ ? *data_ : none;
  }
  /// Whether two lists share their array (then they are equal without a look).
  bool shares(const VectorList& other) const { return data_ == other.data_; }

  void push_back(const Vec3& v) { own().push_back(v); }
  template <class It>
  void insert(const Vec3* at, It first, It last) {
    const std::size_t offset = static_cast<std::size_t>(at - begin());
    auto& v = own();
    v.insert(v.begin() + static_cast<std::ptrdiff_t>(offset), first, last);
  }

  friend bool operator==(const VectorList& a, const VectorList& b) { return a.shares(b) || a.values() == b.values(); }

 private:
  std::vector<Vec3>& own() {
    if (!data_ || data_.use_count() > 1) data_ = std::make_shared<std::vector<Vec3>>(values());
    return *data_;
  }
  /// Never changed while shared.
  std::shared_ptr<std::vector<Vec3>> data_;
};

/// A parameter's value; the alternative follows the declared vm_param_type:
/// FLOAT and INT -> double, VECTOR -> Vec3, COLOR -> Color5, STRING ->
/// std::string, BOOL -> bool, VECTOR_LIST -> VectorList, FILE -> std::string
/// (the found path), FUNCTION -> FunctionRef (function.hpp; compared by identity),
/// IMAGE -> the found path in the description, an ImageRef (image.hpp; compared
/// by identity) once the kernel has read the file for the plugin.
using ParameterValue = std::variant<double, Vec3, Color5, std::string, bool, VectorList, FunctionRef, ImageRef>;

struct Parameter {
  std::string name;
  ParameterValue value;
  SourceLocation where;        ///< unknown (line 0) when the value is the declared default
  bool given = false;          ///< written in the scene, not defaulted
  mutable bool read = false;   ///< set by ParameterMap lookups
};

/// Thrown by ParameterMap on a missing or mistyped parameter, and by a
/// plugin that rejects a value; the SDK's entry point turns it into an
/// error message at the C boundary.
class ParameterError : public std::runtime_error {
 public:
  ParameterError(const std::string& message, SourceLocation where)
      : std::runtime_error(message), where_(std::move(where)) {}
  const SourceLocation& where() const { return where_; }

 private:
  SourceLocation where_;
};

/// What a plugin finds suspect but accepts (POV-Ray warns and renders on:
/// a triangle without area, a mesh's degenerate faces).
struct PluginWarning {
  std::string message;
  SourceLocation where;
};

class ParameterMap {
 public:
  ParameterMap() = default;
  explicit ParameterMap(SourceLocation owner) : owner_(std::move(owner)) {}

  void set(Parameter p) {
    for (auto& existing : entries_)
      if (existing.name == p.name) { existing = std::move(p); return; }
    entries_.push_back(std::move(p));
  }

  bool has(const std::string& name) const { return find(name) != nullptr; }

  /// Whether the scene wrote the parameter (rather than it being the
  /// declared default). Does not count as reading it.
  bool given(const std::string& name) const {
    const Parameter* p = find(name);
    return p && p->given;
  }

  double get_float(const std::string& name) const { return get<double>(name, "a float"); }
  int get_int(const std::string& name) const {
    const double v = get<double>(name, "an integer");
    if (v != static_cast<double>(static_cast<int>(v)))
      throw ParameterError("'" + name + "' must be a whole number", where(name));
    return static_cast<int>(v);
  }
  Vec3 get_vector(const std::string& name) const { return get<Vec3>(name, "a vector"); }
  Color5 get_color(const std::string& name) const { return get<Color5>(name, "a colour"); }
  std::string get_string(const std::string& name) const { return get<std::string>(name, "a string"); }
  bool get_bool(const std::string& name) const { return get<bool>(name, "a boolean"); }
  const VectorList& get_vector_list(const std::string& name) const { return get<VectorList>(name, "a vector list"); }
  /// A VM_PARAM_FILE parameter: the path the language found.
  std::string get_file(const std::string& name) const { return get<std::string>(name, "a file name"); }
  /// A VM_PARAM_FUNCTION parameter; never null when given.
  const FunctionRef& get_function(const std::string& name) const { return get<FunctionRef>(name, "a function"); }
  /// A VM_PARAM_IMAGE parameter: the file's pixels; never null when given.
  const ImageRef& get_image(const std::string& name) const { return get<ImageRef>(name, "an image"); }

  /// Where a parameter was written (or the owning block, if it was defaulted).
  SourceLocation where(const std::string& name) const {
    const Parameter* p = find(name);
    return p && p->where.known() ? p->where : owner_;
  }
  const SourceLocation& owner() const { return owner_; }

  /// Parameters the scene gave that no lookup read.
  std::vector<const Parameter*> unread() const {
    std::vector<const Parameter*> out;
    for (const auto& p : entries_)
      if (p.given && !p.read) out.push_back(&p);
    return out;
  }
  const std::vector<Parameter>& entries() const { return entries_; }

  /// A plugin's warning about its parameters; the loader reports it with
  /// its position, as it does an unused parameter.
  void warn(std::string message, SourceLocation where) const {
    warnings_.push_back(PluginWarning{std::move(message), std::move(where)});
  }
  const std::vector<PluginWarning>& warnings() const { return warnings_; }

 private:
  const Parameter* find(const std::string& name) const {
    for (const auto& p : entries_)
      if (p.name == name) return &p;
    return nullptr;
  }
  template <class T>
  const T& get(const std::string& name, const char* what) const {
    const Parameter* p = find(name);
    if (!p) throw ParameterError("missing parameter '" + name + "'", owner_);
    p->read = true;
    if (const T* v = std::get_if<T>(&p->value)) return *v;
    throw ParameterError("parameter '" + name + "' is not " + std::string(what), where(name));
  }

  SourceLocation owner_;
  std::vector<Parameter> entries_;
  mutable std::vector<PluginWarning> warnings_;
};

}  // namespace vermeer
