#pragma once
// What a plugin source file includes. It declares its parameters as data
// and registers one class with one macro:
//
//   const vm_param_decl kParams[] = {
//       vermeer::required("center", VM_PARAM_VECTOR, "centre of the sphere", vermeer::Positional),
//       vermeer::with_default("radius", 1.0, "radius"),
//   };
//   VERMEER_PRIMITIVE_PLUGIN(Sphere, "sphere", "a sphere", kParams)
//
// The class needs a constructor taking const vermeer::ParameterMap&. The
// macro defines the one C entry point and keeps every exception on this
// side of the boundary.

#include <vermeer/camera.hpp>
#include <vermeer/light.hpp>
#include <vermeer/parameters.hpp>
#include <vermeer/plugin_abi.h>
#include <vermeer/primitive.hpp>

#include <cstdio>
#include <cstring>
#include <exception>
#include <new>

namespace vermeer {

enum ParamPlacement { Named = 0, Positional = 1 };

constexpr vm_param_decl required(const char* name, vm_param_type type, const char* description,
                                 ParamPlacement placement = Named) {
  return vm_param_decl{name, type, placement == Positional, 1, {0, 0, 0, 0, 0}, nullptr, description};
}
constexpr vm_param_decl with_default(const char* name, double value, const char* description,
                                     vm_param_type type = VM_PARAM_FLOAT, ParamPlacement placement = Named) {
  return vm_param_decl{name, type, placement == Positional, 0, {value, 0, 0, 0, 0}, nullptr, description};
}
constexpr vm_param_decl with_default(const char* name, Vec3 value, const char* description,
                                     ParamPlacement placement = Named) {
  return vm_param_decl{name, VM_PARAM_VECTOR, placement == Positional, 0, {value.x, value.y, value.z, 0, 0},
                       nullptr, description};
}
constexpr vm_param_decl with_default(const char* name, Color5 value, const char* description,
                                     ParamPlacement placement = Named) {
  return vm_param_decl{name,    VM_PARAM_COLOR, placement == Positional, 0,
                       {value.red, value.green, value.blue, value.filter, value.transmit}, nullptr,
                       description};
}
constexpr vm_param_decl flag(const char* name, const char* description) {
  return vm_param_decl{name, VM_PARAM_BOOL, 0, 0, {0, 0, 0, 0, 0}, nullptr, description};
}

namespace detail {

inline void copy_text(char* out, size_t size, const char* text) {
  std::snprintf(out, size, "%s", text ? text : "");
}

/// Runs a factory, turning any exception into a vm_error.
template <class Base, class Factory>
void* guarded_create(const void* parameters, vm_error* error, Factory make) {
  *error = vm_error{};
  try {
    Base* object = make(*static_cast<const ParameterMap*>(parameters));
    return static_cast<void*>(object);
  } catch (const ParameterError& e) {
    copy_text(error->message, sizeof error->message, e.what());
    copy_text(error->file, sizeof error->file, e.where().file.c_str());
    error->line = e.where().line;
    error->column = e.where().column;
  } catch (const std::bad_alloc&) {
    copy_text(error->message, sizeof error->message, "out of memory");
  } catch (const std::exception& e) {
    copy_text(error->message, sizeof error->message, e.what());
  } catch (...) {
    copy_text(error->message, sizeof error->message, "unknown exception");
  }
  return nullptr;
}

}  // namespace detail
}  // namespace vermeer

#define VERMEER_DEFINE_PLUGIN_(KIND, BASE, CLASS, KEYWORD, SUMMARY, PARAMS)                          \
  extern "C" __attribute__((visibility("default"))) const vm_plugin_descriptor*                  \
  vermeer_plugin_descriptor(void) {                                                              \
    static const vm_plugin_descriptor descriptor = {                                             \
        VERMEER_PLUGIN_ABI_VERSION,                                                              \
        KIND,                                                                                    \
        KEYWORD,                                                                                 \
        SUMMARY,                                                                                 \
        PARAMS,                                                                                  \
        static_cast<uint32_t>(sizeof(PARAMS) / sizeof((PARAMS)[0])),                             \
        [](const void* parameters, vm_error* error) -> void* {                                   \
          return ::vermeer::detail::guarded_create<BASE>(                                        \
              parameters, error, [](const ::vermeer::ParameterMap& p) -> BASE* { return new CLASS(p); }); \
        },                                                                                       \
        [](void* object) { delete static_cast<BASE*>(object); },                                \
    };                                                                                           \
    return &descriptor;                                                                          \
  }

#define VERMEER_PRIMITIVE_PLUGIN(CLASS, KEYWORD, SUMMARY, PARAMS) \
  VERMEER_DEFINE_PLUGIN_(VM_PLUGIN_PRIMITIVE, ::vermeer::Primitive, CLASS, KEYWORD, SUMMARY, PARAMS)
#define VERMEER_CAMERA_PLUGIN(CLASS, KEYWORD, SUMMARY, PARAMS) \
  VERMEER_DEFINE_PLUGIN_(VM_PLUGIN_CAMERA, ::vermeer::Camera, CLASS, KEYWORD, SUMMARY, PARAMS)
#define VERMEER_LIGHT_PLUGIN(CLASS, KEYWORD, SUMMARY, PARAMS) \
  VERMEER_DEFINE_PLUGIN_(VM_PLUGIN_LIGHT, ::vermeer::Light, CLASS, KEYWORD, SUMMARY, PARAMS)
