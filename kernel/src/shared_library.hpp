#pragma once
// A loaded shared library: dlopen/dlsym/dlclose behind RAII, with every
// failure turned into a message that names the file and quotes dlerror().
// Used only by the plugin registry.

#include <filesystem>
#include <string>

namespace vermeer {

class SharedLibrary {
 public:
  /// dlopen(path, RTLD_NOW | RTLD_LOCAL). RTLD_NOW so that a plugin with an
  /// unresolved symbol fails here, with the plugin's name, rather than in
  /// the middle of a render; RTLD_LOCAL so that plugins cannot see (or
  /// clash with) each other's symbols. Throws KernelError naming the file,
  /// its path and dlerror().
  explicit SharedLibrary(const std::filesystem::path& path);
  ~SharedLibrary();

  SharedLibrary(SharedLibrary&& other) noexcept;
  SharedLibrary& operator=(SharedLibrary&& other) noexcept;
  SharedLibrary(const SharedLibrary&) = delete;
  SharedLibrary& operator=(const SharedLibrary&) = delete;

  /// The address of a symbol, or nullptr with dlerror()'s text in *error.
  void* symbol(const char* name, std::string* error = nullptr) const;

  const std::filesystem::path& path() const { return path_; }

 private:
  void close() noexcept;

  std::filesystem::path path_;
  void* handle_ = nullptr;
};

/// "plugin NAME (PATH)": how every loader message names a plugin file, so
/// that the user sees at once which file and where it was found.
std::string describe_plugin_file(const std::filesystem::path& path);

}  // namespace vermeer
