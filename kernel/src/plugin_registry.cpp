// Plugin loading and object creation (DESIGN-NOTES 4: plugins declare,
// the loader checks). The model is Mitsuba 3's src/core/plugin.cpp: one C
// entry symbol, RTLD_LOCAL, every failure naming the plugin and its path,
// a guarded registry. What Vermeer adds is the descriptor check: a plugin's
// declaration becomes scene-language syntax, so the loader refuses one that
// the language could not parse unambiguously, before anyone reads it.
//
// Lifetime: each loaded library is held by a shared_ptr that the registry
// and every object the plugin created share (the object's deleter keeps a
// copy). The registry's destructor drops its references, which closes every
// library that has no live objects; a library whose objects outlive the
// registry stays mapped until the last of them is destroyed, so destroy()
// and the objects' vtables never point at unmapped code.
//
// Threads: loading is serialised by a mutex, and create_*() takes the same
// mutex only to look the plugin up, so objects may be created from several
// threads at once. catalog() hands out a reference to data that loading
// changes: load everything first, then read the catalog.

#include <vermeer/kernel/error.hpp>
#include <vermeer/kernel/plugin_docs.hpp>
#include <vermeer/kernel/plugin_registry.hpp>
#include <vermeer/kernel/image_io.hpp>

#include "shared_library.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <mutex>
#include <string_view>
#include <system_error>
#include <type_traits>
#include <utility>

namespace vermeer {

namespace {

namespace fs = std::filesystem;

struct LoadedPlugin {
  std::shared_ptr<const SharedLibrary> library;
  const vm_plugin_descriptor* descriptor = nullptr;  ///< static data inside library
  PluginDeclaration declaration;
  fs::path identity;  ///< canonical path, to make loading the same file twice a no-op
};

bool is_identifier(std::string_view text) {
  if (text.empty()) return false;
  const auto alpha = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; };
  if (!alpha(text.front())) return false;
  return std::all_of(text.begin(), text.end(), [&](char c) { return alpha(c) || (c >= '0' && c <= '9'); });
}

/// The integer a plugin wrote into one of the descriptor's enum fields.
/// A foreign plugin may have written any value, and loading one outside
/// the enumerators' range as the enum is undefined behaviour (the
/// sanitizer job's -fsanitize=enum caught it), so the bytes are read as
/// the underlying integer and checked before the field is used.
template <class Enum>
long raw_value(const Enum& field) {
  std::underlying_type_t<Enum> value;
  std::memcpy(&value, &field, sizeof value);
  return static_cast<long>(value);
}

bool known_kind(long kind) {
  return kind == VM_PLUGIN_PRIMITIVE || kind == VM_PLUGIN_CAMERA || kind == VM_PLUGIN_LIGHT;
}

bool known_type(long type) { return type >= VM_PARAM_FLOAT && type <= VM_PARAM_IMAGE; }

bool is_whole(double value) {
  // The range check keeps the later cast to int (ParameterMap::get_int) defined.
  return std::isfinite(value) && value == std::trunc(value) &&
         value >= static_cast<double>(std::numeric_limits<int>::min()) &&
         value <= static_cast<double>(std::numeric_limits<int>::max());
}

std::string text_or_empty(const char* text) { return text ? std::string(text) : std::string(); }

std::string in_quotes(const std::string& name) { return "'" + name + "'"; }

// The C default turned into the alternative the declared type reads as, so
// that a defaulted parameter looks to the plugin exactly like a given one.
ParameterValue default_of(const vm_param_decl& decl) {
  const double* v = decl.default_value;
  switch (decl.type) {
    case VM_PARAM_FLOAT:
    case VM_PARAM_INT: return v[0];
    case VM_PARAM_VECTOR: return Vec3(v[0], v[1], v[2]);
    case VM_PARAM_COLOR: return Color5{v[0], v[1], v[2], v[3], v[4]};
    case VM_PARAM_STRING: return text_or_empty(decl.default_string);
    case VM_PARAM_BOOL: return v[0] != 0.0;
    case VM_PARAM_VECTOR_LIST: return VectorList{};
    case VM_PARAM_FILE: return text_or_empty(decl.default_string);  // the extension tried when none is given
    case VM_PARAM_FUNCTION: return FunctionRef{};
    case VM_PARAM_IMAGE: return ImageRef{};
  }
  return 0.0;
}

// Checks everything the language and the loader will rely on, and copies
// the descriptor into C++ data. Nothing is registered if this throws.
PluginDeclaration declaration_from(const vm_plugin_descriptor& d, const fs::path& path) {
  const std::string who = describe_plugin_file(path);
  const auto fail = [&](const std::string& why) { throw KernelError(who + ": " + why); };

  if (!d.keyword || !*d.keyword) fail("its descriptor has no keyword");
  const std::string keyword = d.keyword;
  if (!is_identifier(keyword)) fail("keyword " + in_quotes(keyword) + " is not an identifier");
  const std::string what = in_quotes(keyword);
  if (!known_kind(raw_value(d.kind))) fail(what + " has unknown kind " + std::to_string(raw_value(d.kind)));
  if (!d.create) fail(what + " has no create function");
  if (!d.destroy) fail(what + " has no destroy function");
  if (d.param_count > 0 && !d.params)
    fail(what + " declares " + std::to_string(d.param_count) + " parameters but no parameter table");

  PluginDeclaration out;
  out.kind = d.kind;
  out.keyword = keyword;
  out.summary = text_or_empty(d.summary);
  out.file = path.string();

  // Names, not pointers: out.parameters grows in the loop.
  std::string first_named, optional_positional;
  for (uint32_t i = 0; i < d.param_count; ++i) {
    const vm_param_decl& p = d.params[i];
    if (!p.name || !*p.name) fail(what + " parameter " + std::to_string(i + 1) + " has no name");
    const std::string name = p.name;
    if (!is_identifier(name)) fail(what + " parameter " + in_quotes(name) + " is not an identifier");
    if (!known_type(raw_value(p.type)))
      fail(what + " parameter " + in_quotes(name) + " has unknown type " + std::to_string(raw_value(p.type)));
    if (out.find(name)) fail(what + " declares parameter " + in_quotes(name) + " twice");
    if (p.positional && !first_named.empty())
      fail(what + " positional parameter " + in_quotes(name) + " comes after named parameter " +
           in_quotes(first_named) + "; positional parameters must come first");
    // A positional vector list takes every value after the other
    // positionals, so it must be the last of them.
    if (i > 0 && d.params[i - 1].positional && d.params[i - 1].type == VM_PARAM_VECTOR_LIST && p.positional)
      fail(what + " positional parameter " + in_quotes(name) + " follows the positional vector list " +
           in_quotes(d.params[i - 1].name) + ", which must be the last positional");
    if (p.positional && p.type == VM_PARAM_FUNCTION)
      fail(what + " parameter " + in_quotes(name) + " is a function, which must be named");
    // `k { a, b }` with a optional and b required cannot be parsed: a lone
    // value would be both.
    if (p.positional && p.required && !optional_positional.empty())
      fail(what + " required positional parameter " + in_quotes(name) + " follows optional positional parameter " +
           in_quotes(optional_positional));
    if (!p.required && p.type == VM_PARAM_INT && !is_whole(p.default_value[0]))
      fail(what + " parameter " + in_quotes(name) + " is an int but its default " +
           format_parameter_value(p.default_value[0]) + " is not a whole number");

    ParameterDeclaration decl;
    decl.name = name;
    decl.type = p.type;
    decl.positional = p.positional != 0;
    decl.required = p.required != 0;
    decl.default_value = default_of(p);
    decl.description = text_or_empty(p.description);
    if (!decl.positional && first_named.empty()) first_named = name;
    if (decl.positional && !decl.required) optional_positional = name;
    out.parameters.push_back(std::move(decl));
  }
  return out;
}

const char* value_kind(const ParameterValue& value) {
  struct Visitor {
    const char* operator()(double) const { return "a float"; }
    const char* operator()(const Vec3&) const { return "a vector"; }
    const char* operator()(const Color5&) const { return "a colour"; }
    const char* operator()(const std::string&) const { return "a string"; }
    const char* operator()(bool) const { return "a boolean"; }
    const char* operator()(const VectorList&) const { return "a vector list"; }
    const char* operator()(const FunctionRef&) const { return "a function"; }
    const char* operator()(const ImageRef&) const { return "an image"; }
  };
  return std::visit(Visitor{}, value);
}

const char* expected_kind(vm_param_type type) {
  switch (type) {
    case VM_PARAM_FLOAT: return "a float";
    case VM_PARAM_INT: return "a whole number";
    case VM_PARAM_VECTOR: return "a vector";
    case VM_PARAM_COLOR: return "a colour";
    case VM_PARAM_STRING: return "a string";
    case VM_PARAM_BOOL: return "a boolean";
    case VM_PARAM_VECTOR_LIST: return "a vector list";
    case VM_PARAM_FILE: return "a file name";
    case VM_PARAM_FUNCTION: return "a function";
    case VM_PARAM_IMAGE: return "an image file name";
  }
  return "a value";
}

// The given value as the declared type reads it. Only the promotions that
// plugin_abi.h documents are made (float -> vector, vector -> colour), plus
// float -> bool, since POV-Ray's booleans are floats; anything else is the
// scene's mistake and is reported at the value.
ParameterValue checked_value(const std::string& keyword, const ParameterDeclaration& decl, const Parameter& given,
                             const SourceLocation& where) {
  const auto mistyped = [&]() -> KernelError {
    return KernelError(keyword + ": parameter " + in_quotes(decl.name) + " must be " + expected_kind(decl.type) +
                           ", not " + value_kind(given.value),
                       where);
  };
  const ParameterValue& v = given.value;
  switch (decl.type) {
    case VM_PARAM_FLOAT:
      if (std::holds_alternative<double>(v)) return v;
      throw mistyped();
    case VM_PARAM_INT:
      if (const double* d = std::get_if<double>(&v)) {
        if (std::isfinite(*d) && *d == std::trunc(*d) && !is_whole(*d))
          throw KernelError(keyword + ": parameter " + in_quotes(decl.name) +
                                " is out of range for an int: " + format_parameter_value(*d),
                            where);
        if (!is_whole(*d))
          throw KernelError(keyword + ": parameter " + in_quotes(decl.name) + " must be a whole number, not " +
                                format_parameter_value(*d),
                            where);
        return v;
      }
      throw mistyped();
    case VM_PARAM_VECTOR:
      if (std::holds_alternative<Vec3>(v)) return v;
      if (const double* d = std::get_if<double>(&v)) return Vec3(*d);
      throw mistyped();
    case VM_PARAM_COLOR:
      if (std::holds_alternative<Color5>(v)) return v;
      if (const Vec3* rgb = std::get_if<Vec3>(&v)) return Color5{rgb->x, rgb->y, rgb->z, 0.0, 0.0};
      throw mistyped();
    case VM_PARAM_STRING:
      if (std::holds_alternative<std::string>(v)) return v;
      throw mistyped();
    case VM_PARAM_BOOL:
      if (std::holds_alternative<bool>(v)) return v;
      if (const double* d = std::get_if<double>(&v)) return *d != 0.0;
      throw mistyped();
    case VM_PARAM_VECTOR_LIST:
      if (std::holds_alternative<VectorList>(v)) return v;
      throw mistyped();
    case VM_PARAM_FILE:
      if (std::holds_alternative<std::string>(v)) return v;
      throw mistyped();
    case VM_PARAM_FUNCTION:
      if (const FunctionRef* f = std::get_if<FunctionRef>(&v); f && *f) return v;
      throw mistyped();
    case VM_PARAM_IMAGE:
      // The kernel reads the file the language found, through its
      // image-file module, so the plugin never links an image library.
      if (const ImageRef* i = std::get_if<ImageRef>(&v); i && *i) return v;
      if (const std::string* path = std::get_if<std::string>(&v)) {
        FloatImage file;
        try {
          file = read_image_file(*path);
        } catch (const KernelError& e) {
          throw KernelError(keyword + ": " + e.what(), where);
        }
        auto image = std::make_shared<Image>();
        image->width = file.width;
        image->height = file.height;
        image->channels = file.channels;
        image->bits_per_sample = file.bits_per_sample;
        image->pixels = std::move(file.pixels);
        image->palette_indices = std::move(file.palette_indices);
        return ImageRef(std::move(image));
      }
      throw mistyped();
  }
  throw mistyped();
}

fs::path identity_of(const fs::path& path) {
  std::error_code ec;
  fs::path canonical = fs::weakly_canonical(path, ec);
  return ec ? path : canonical;
}

}  // namespace

struct PluginRegistry::Impl {
  mutable std::mutex mutex;
  PluginCatalog catalog;
  // unique_ptr: create_*() keeps a LoadedPlugin* after releasing the lock,
  // and a later load may grow the vector.
  std::vector<std::unique_ptr<const LoadedPlugin>> plugins;

  void load(const fs::path& file);
  const LoadedPlugin& find(vm_plugin_kind kind, const description::PluginCall& call) const;
  template <class T>
  PluginObject<T> create(vm_plugin_kind kind, const description::PluginCall& call,
                         std::vector<std::string>* warnings = nullptr) const;
};

void PluginRegistry::Impl::load(const fs::path& file) {
  // Absolute, because dlopen() searches LD_LIBRARY_PATH for a name without
  // a slash, and because messages should say where the file was.
  std::error_code ec;
  fs::path path = fs::absolute(file, ec);
  if (ec) path = file;
  path = path.lexically_normal();
  const std::string who = describe_plugin_file(path);

  std::lock_guard lock(mutex);
  const fs::path identity = identity_of(path);
  for (const auto& loaded : plugins)
    if (loaded->identity == identity) return;  // e.g. a folder listed twice under different names

  auto library = std::make_shared<const SharedLibrary>(path);
  std::string dl_error;
  void* entry_address = library->symbol(VERMEER_PLUGIN_ENTRY_SYMBOL, &dl_error);
  if (!entry_address)
    throw KernelError(who + " is not a Vermeer plugin: it has no entry point '" VERMEER_PLUGIN_ENTRY_SYMBOL "' (" +
                      dl_error + ")");
  const auto entry = reinterpret_cast<vm_plugin_entry_fn>(entry_address);

  const vm_plugin_descriptor* descriptor = nullptr;
  try {
    descriptor = entry();
  } catch (const std::exception& e) {
    throw KernelError(who + ": its entry point threw: " + e.what());
  } catch (...) {
    throw KernelError(who + ": its entry point threw an exception");
  }
  if (!descriptor) throw KernelError(who + ": its entry point returned no descriptor");
  // The version first: with another ABI, no other field can be trusted to
  // be where this SDK's header says it is.
  if (descriptor->abi_version != VERMEER_PLUGIN_ABI_VERSION)
    throw KernelError(who + " was built for plugin ABI version " + std::to_string(descriptor->abi_version) +
                      ", but this Vermeer needs ABI version " + std::to_string(VERMEER_PLUGIN_ABI_VERSION) +
                      "; rebuild the plugin against this Vermeer's SDK");

  PluginDeclaration declaration = declaration_from(*descriptor, path);
  if (const PluginDeclaration* earlier = catalog.find(declaration.kind, declaration.keyword))
    throw KernelError(who + " declares " + to_string(declaration.kind) + " " + in_quotes(declaration.keyword) +
                      ", which " + describe_plugin_file(earlier->file) + " already declared");

  auto loaded = std::make_unique<LoadedPlugin>();
  loaded->library = std::move(library);
  loaded->descriptor = descriptor;
  loaded->declaration = declaration;
  loaded->identity = identity;
  // Both inserts or neither: a failed push_back must not leave a catalog
  // entry whose plugin is not loaded.
  plugins.reserve(plugins.size() + 1);
  catalog.plugins.reserve(catalog.plugins.size() + 1);
  catalog.plugins.push_back(std::move(declaration));
  plugins.push_back(std::move(loaded));
}

const LoadedPlugin& PluginRegistry::Impl::find(vm_plugin_kind kind, const description::PluginCall& call) const {
  std::lock_guard lock(mutex);
  for (const auto& loaded : plugins)
    if (loaded->declaration.kind == kind && loaded->declaration.keyword == call.keyword) return *loaded;
  throw KernelError(
      "unknown " + std::string(to_string(kind)) + " " + in_quotes(call.keyword) + ": no loaded plugin declares it",
      call.where);
}

template <class T>
PluginObject<T> PluginRegistry::Impl::create(vm_plugin_kind kind, const description::PluginCall& call,
                                             std::vector<std::string>* warnings) const {
  const LoadedPlugin& plugin = find(kind, call);
  const PluginDeclaration& decl = plugin.declaration;
  const std::string& keyword = decl.keyword;
  // Errors about one value point at it; the rest at the plugin call.
  const auto at = [&](const SourceLocation& where) { return where.known() ? where : call.where; };

  ParameterMap map(call.where);
  for (const Parameter& given : call.parameters) {
    const ParameterDeclaration* p = decl.find(given.name);
    if (!p) {
      std::string known;
      for (const auto& q : decl.parameters) known += (known.empty() ? "" : ", ") + q.name;
      throw KernelError(keyword + ": unknown parameter " + in_quotes(given.name) +
                            (known.empty() ? " (it takes none)" : " (it takes " + known + ")"),
                        at(given.where));
    }
    map.set(Parameter{given.name, checked_value(keyword, *p, given, at(given.where)), given.where, true, false});
  }
  for (const auto& p : decl.parameters) {
    if (map.has(p.name)) continue;
    if (p.required) throw KernelError(keyword + ": missing required parameter " + in_quotes(p.name), call.where);
    map.set(Parameter{p.name, p.default_value, SourceLocation{}, false, false});
  }

  vm_error error{};
  void* raw = nullptr;
  try {
    raw = plugin.descriptor->create(&map, &error);
  } catch (...) {
    // A hand-written plugin without the SDK's guard; keep the render alive.
    raw = nullptr;
    std::snprintf(error.message, sizeof error.message, "%s", "threw an exception out of create()");
  }
  if (!raw) {
    error.message[sizeof error.message - 1] = '\0';
    error.file[sizeof error.file - 1] = '\0';
    std::string message = error.message[0] ? error.message : "failed without saying why";
    SourceLocation where = call.where;
    if (error.line > 0) where = SourceLocation{error.file[0] ? error.file : call.where.file, error.line, error.column};
    throw KernelError(keyword + ": " + message, where);
  }

  // The deleter holds the library, so the plugin's destroy() stays mapped
  // for as long as the object lives; it lets go once the object is gone
  // (unique_ptr::reset keeps the deleter, and with it the library, alive).
  PluginObject<T> object(static_cast<T*>(raw),
                         [library = plugin.library, destroy = plugin.descriptor->destroy](T* created) mutable {
                           destroy(static_cast<void*>(created));
                           library.reset();
                         });

  const auto unread = map.unread();
  if (!unread.empty()) {
    std::string message = keyword + ": parameter " + in_quotes(unread.front()->name) + " was given but not used";
    if (unread.size() > 1) {
      message += " (nor were";
      for (std::size_t i = 1; i < unread.size(); ++i) message += (i > 1 ? ", " : " ") + in_quotes(unread[i]->name);
      message += ")";
    }
    const SourceLocation where = at(unread.front()->where);
    object.reset();
    throw KernelError(message, where);
  }
  if (warnings)
    for (const PluginWarning& w : map.warnings()) {
      const SourceLocation where = at(w.where);
      std::string line = where.file;
      line += ':';
      line += std::to_string(where.line);
      line += ':';
      line += std::to_string(where.column);
      line += ": warning: ";
      line += keyword;
      line += ": ";
      line += w.message;
      warnings->push_back(std::move(line));
    }
  return object;
}

PluginRegistry::PluginRegistry() : impl_(std::make_unique<Impl>()) {}
PluginRegistry::~PluginRegistry() = default;

std::vector<fs::path> PluginRegistry::default_search_path(const fs::path& executable) {
  std::vector<fs::path> out;
  const auto add = [&](fs::path folder) {
    if (folder.empty()) return;
    std::error_code ec;
    fs::path absolute = fs::absolute(folder, ec);
    if (!ec) folder = std::move(absolute);
    folder = folder.lexically_normal();
    // "/a/b/" and "/a/b" are one folder.
    if (!folder.has_filename() && folder.has_relative_path()) folder = folder.parent_path();
    if (std::find(out.begin(), out.end(), folder) == out.end()) out.push_back(std::move(folder));
  };

  // A bare name (argv[0] found through PATH) says nothing about where the
  // binary is; the kernel knows better.
  fs::path binary = executable;
  if (!binary.has_parent_path()) {
    std::error_code ec;
    fs::path self = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) binary = self;
  }
  std::vector<fs::path> builtin_candidates;
  if (binary.has_parent_path()) {
    std::error_code ec;
    fs::path absolute = fs::absolute(binary, ec);
    const fs::path dir = (ec ? binary : absolute).parent_path();
    builtin_candidates.push_back(dir / "plugins");
    builtin_candidates.push_back(dir / VERMEER_PLUGIN_DIR_FROM_BIN);
  }
#ifdef VERMEER_INSTALL_PLUGIN_DIR
  builtin_candidates.emplace_back(VERMEER_INSTALL_PLUGIN_DIR);
#endif
  // One built-in folder only: see the header.
  for (const auto& candidate : builtin_candidates) {
    std::error_code ec;
    if (fs::is_directory(candidate, ec)) {
      add(candidate);
      break;
    }
  }
  if (out.empty() && !builtin_candidates.empty()) add(builtin_candidates.front());
  if (const char* env = std::getenv("VERMEER_PLUGIN_PATH")) {
    std::string_view rest = env;
    while (!rest.empty()) {
      const auto colon = rest.find(':');
      add(fs::path(std::string(rest.substr(0, colon))));
      if (colon == std::string_view::npos) break;
      rest.remove_prefix(colon + 1);
    }
  }
  return out;
}

void PluginRegistry::load_directory(const fs::path& folder) {
  std::error_code ec;
  const fs::file_status status = fs::status(folder, ec);
  if (!fs::exists(status)) return;  // search paths name folders that need not exist
  if (!fs::is_directory(status)) throw KernelError("plugin folder " + folder.string() + " is not a folder");

  std::vector<fs::path> files;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->path().extension() != ".so") continue;
    std::error_code type_error;
    if (!it->is_regular_file(type_error)) continue;  // a folder named x.so, a dangling link
    files.push_back(it->path());
  }
  if (ec) throw KernelError("cannot read plugin folder " + folder.string() + ": " + ec.message());
  // Directory order is the file system's whim; sorted, the same folder
  // always loads the same way (and a duplicate keyword always blames the
  // same file).
  std::sort(files.begin(), files.end(),
            [](const fs::path& a, const fs::path& b) { return a.filename().string() < b.filename().string(); });
  for (const auto& file : files) impl_->load(file);
}

void PluginRegistry::load_file(const fs::path& file) { impl_->load(file); }

const PluginCatalog& PluginRegistry::catalog() const { return impl_->catalog; }

PluginObject<Primitive> PluginRegistry::create_primitive(const description::PluginCall& call,
                                                         std::vector<std::string>* warnings) const {
  return impl_->create<Primitive>(VM_PLUGIN_PRIMITIVE, call, warnings);
}

PluginObject<Camera> PluginRegistry::create_camera(const description::PluginCall& call) const {
  return impl_->create<Camera>(VM_PLUGIN_CAMERA, call);
}

PluginObject<Light> PluginRegistry::create_light(const description::PluginCall& call) const {
  return impl_->create<Light>(VM_PLUGIN_LIGHT, call);
}

}  // namespace vermeer
