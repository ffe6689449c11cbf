#pragma once
// Finds, loads and checks plugins, and builds objects from them. The only
// place that calls dlopen; nothing else in the kernel names a plugin.

#include <vermeer/camera.hpp>
#include <vermeer/description/scene.hpp>
#include <vermeer/light.hpp>
#include <vermeer/plugin_declaration.hpp>
#include <vermeer/primitive.hpp>

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace vermeer {

/// Owns an object a plugin created and gives it back to the plugin's own
/// destroy() (the object was allocated on the plugin's side).
template <class T>
using PluginObject = std::unique_ptr<T, std::function<void(T*)>>;

class PluginRegistry {
 public:
  PluginRegistry();
  ~PluginRegistry();
  PluginRegistry(const PluginRegistry&) = delete;
  PluginRegistry& operator=(const PluginRegistry&) = delete;

  /// The folders searched by default, in order: the built-in plugins'
  /// folder, then each entry of VERMEER_PLUGIN_PATH (colon-separated).
  /// The built-in folder is the first that exists of: `plugins` beside the
  /// executable (a build tree), `../lib/vermeer/plugins` beside it (an
  /// install; the libdir as configured), the configured install prefix's. Only one is taken: a build
  /// tree and an install hold the same built-ins, which would otherwise
  /// clash as duplicate keywords. When none exists, the first is listed.
  static std::vector<std::filesystem::path> default_search_path(const std::filesystem::path& executable);

  /// Loads every `.so` in a folder (a missing folder is skipped). Throws
  /// KernelError naming the file: dlopen/dlsym failure with dlerror(), an
  /// ABI mismatch with both versions, or a keyword already registered
  /// (naming both files).
  void load_directory(const std::filesystem::path& folder);
  void load_file(const std::filesystem::path& file);

  /// Every loaded plugin's declaration.
  const PluginCatalog& catalog() const;

  /// Builds an object from a plugin call: fills declared defaults, checks
  /// required parameters, calls the plugin and reports the parameters the
  /// scene gave that the plugin never read. Throws KernelError with the
  /// offending position.
  /// The plugin's warnings (ParameterMap::warn) are appended to `warnings`,
  /// each as `file:line:column: warning: keyword: message`, when given.
  PluginObject<Primitive> create_primitive(const description::PluginCall& call,
                                           std::vector<std::string>* warnings = nullptr) const;
  PluginObject<Camera> create_camera(const description::PluginCall& call) const;
  PluginObject<Light> create_light(const description::PluginCall& call) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vermeer
