#pragma once
// A plugin's declaration as C++ data: what the loader reads from a
// plugin's C descriptor, and what the scene language reads to parse that
// plugin's syntax (DESIGN-NOTES 4). Plain data; no loading here.

#include <vermeer/parameters.hpp>
#include <vermeer/plugin_abi.h>

#include <string>
#include <vector>

namespace vermeer {

struct ParameterDeclaration {
  std::string name;
  vm_param_type type = VM_PARAM_FLOAT;
  bool positional = false;
  bool required = false;
  ParameterValue default_value;  ///< meaningful when !required
  std::string description;
};

struct PluginDeclaration {
  vm_plugin_kind kind = VM_PLUGIN_PRIMITIVE;
  std::string keyword;
  std::string summary;
  std::vector<ParameterDeclaration> parameters;  ///< positionals first, in order
  std::string file;                              ///< the shared library it came from

  const ParameterDeclaration* find(const std::string& name) const {
    for (const auto& p : parameters)
      if (p.name == name) return &p;
    return nullptr;
  }
};

/// The declarations of every loaded plugin, by kind and keyword.
struct PluginCatalog {
  std::vector<PluginDeclaration> plugins;

  const PluginDeclaration* find(vm_plugin_kind kind, const std::string& keyword) const {
    for (const auto& p : plugins)
      if (p.kind == kind && p.keyword == keyword) return &p;
    return nullptr;
  }
};

inline const char* to_string(vm_param_type type) {
  switch (type) {
    case VM_PARAM_FLOAT: return "float";
    case VM_PARAM_INT: return "int";
    case VM_PARAM_VECTOR: return "vector";
    case VM_PARAM_COLOR: return "color";
    case VM_PARAM_STRING: return "string";
    case VM_PARAM_BOOL: return "bool";
    case VM_PARAM_VECTOR_LIST: return "vector list";
    case VM_PARAM_FILE: return "file";
    case VM_PARAM_FUNCTION: return "function";
    case VM_PARAM_IMAGE: return "image";
  }
  return "?";
}

inline const char* to_string(vm_plugin_kind kind) {
  switch (kind) {
    case VM_PLUGIN_PRIMITIVE: return "primitive";
    case VM_PLUGIN_CAMERA: return "camera";
    case VM_PLUGIN_LIGHT: return "light";
  }
  return "?";
}

}  // namespace vermeer
