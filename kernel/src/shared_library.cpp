#include "shared_library.hpp"

#include <vermeer/kernel/error.hpp>

#include <dlfcn.h>

#include <utility>

namespace vermeer {

namespace {

// dlerror() returns and clears the last error; it can be NULL when the
// failure left no text (a symbol whose value really is NULL).
std::string last_dl_error() {
  const char* text = dlerror();
  return text ? std::string(text) : std::string("no error text from the dynamic loader");
}

}  // namespace

std::string describe_plugin_file(const std::filesystem::path& path) {
  return "plugin " + path.filename().string() + " (" + path.string() + ")";
}

SharedLibrary::SharedLibrary(const std::filesystem::path& path) : path_(path) {
  dlerror();  // clear a stale error so the one we report is ours
  handle_ = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle_) throw KernelError("cannot load " + describe_plugin_file(path) + ": " + last_dl_error());
}

SharedLibrary::~SharedLibrary() { close(); }

SharedLibrary::SharedLibrary(SharedLibrary&& other) noexcept
    : path_(std::move(other.path_)), handle_(std::exchange(other.handle_, nullptr)) {}

SharedLibrary& SharedLibrary::operator=(SharedLibrary&& other) noexcept {
  if (this != &other) {
    close();
    path_ = std::move(other.path_);
    handle_ = std::exchange(other.handle_, nullptr);
  }
  return *this;
}

void* SharedLibrary::symbol(const char* name, std::string* error) const {
  dlerror();
  void* address = handle_ ? dlsym(handle_, name) : nullptr;
  if (!address && error) *error = handle_ ? last_dl_error() : std::string("library is not open");
  return address;
}

void SharedLibrary::close() noexcept {
  // A failing dlclose leaves the library mapped, which is harmless at this
  // point; there is nobody to report it to from a destructor.
  if (handle_) dlclose(handle_);
  handle_ = nullptr;
}

}  // namespace vermeer
