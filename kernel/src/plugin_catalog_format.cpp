// Documentation from plugin declarations: `vermeer plugins` and
// docs/plugins/. Everything here reads the catalog only; nothing loads.

#include <vermeer/kernel/plugin_docs.hpp>

#include <algorithm>
#include <charconv>
#include <cstddef>
#include <initializer_list>
#include <string_view>
#include <vector>

namespace vermeer {

namespace {

// Concatenation by append. GCC 12 warns falsely (-Wrestrict, PR 105651)
// on `"literal" + std::string` chains; this also allocates once.
std::string cat(std::initializer_list<std::string_view> parts) {
  std::size_t size = 0;
  for (auto part : parts) size += part.size();
  std::string out;
  out.reserve(size);
  for (auto part : parts) out.append(part);
  return out;
}

std::string format_number(double value) {
  // Shortest round-trip text: what was declared as 0.1 prints as 0.1, not
  // 0.10000000000000001, and still reads back exactly.
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

// Sorted copies, so that output does not depend on the order in which the
// plugin folders happened to be read.
std::vector<const PluginDeclaration*> sorted(const PluginCatalog& catalog) {
  std::vector<const PluginDeclaration*> out;
  for (const auto& p : catalog.plugins) out.push_back(&p);
  std::stable_sort(out.begin(), out.end(), [](const PluginDeclaration* a, const PluginDeclaration* b) {
    if (a->kind != b->kind) return a->kind < b->kind;
    return a->keyword < b->keyword;
  });
  return out;
}

std::string default_text(const ParameterDeclaration& p) {
  return p.required ? std::string("required") : cat({"default ", format_parameter_value(p.default_value)});
}

std::string placement_text(const ParameterDeclaration& p) { return p.positional ? "positional" : "named"; }

std::string pad(std::string text, std::size_t width) {
  if (text.size() < width) text.append(width - text.size(), ' ');
  return text;
}

std::string file_name(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// Markdown table cells: a '|' would end the cell, a newline the row.
std::string cell(std::string_view text) {
  std::string out;
  for (char c : text) {
    if (c == '|') out += "\\|";
    else if (c == '\n') out += ' ';
    else out += c;
  }
  return out;
}

const char* kind_heading(vm_plugin_kind kind) {
  switch (kind) {
    case VM_PLUGIN_PRIMITIVE: return "Primitives";
    case VM_PLUGIN_CAMERA: return "Cameras";
    case VM_PLUGIN_LIGHT: return "Lights";
  }
  return "Other";
}

// How a value of this type is written in a syntax summary.
std::string placeholder(vm_param_type type) {
  switch (type) {
    case VM_PARAM_FLOAT: return "FLOAT";
    case VM_PARAM_INT: return "INT";
    case VM_PARAM_VECTOR: return "<VECTOR>";
    case VM_PARAM_COLOR: return "COLOR";
    case VM_PARAM_STRING: return "\"STRING\"";
    case VM_PARAM_BOOL: return "";
    case VM_PARAM_VECTOR_LIST: return "{ COUNT, <VECTOR>, ... }";
    case VM_PARAM_FILE: return "\"FILE\"";
    case VM_PARAM_FUNCTION: return "{ FUNCTION }";
    case VM_PARAM_IMAGE: return "\"IMAGE FILE\"";
  }
  return "VALUE";
}

// POV-Ray's documentation style: `sphere { <center>, radius [hollow] }`,
// optional items in brackets.
std::string syntax(const PluginDeclaration& plugin) {
  std::string out = cat({plugin.keyword, " {"});
  bool first_positional = true;
  for (const auto& p : plugin.parameters) {
    if (!p.positional) continue;
    std::string item = p.type == VM_PARAM_VECTOR ? cat({"<", p.name, ">"}) : p.name;
    if (!first_positional) item = cat({", ", item});
    out += p.required ? cat({" ", item}) : cat({" [", item, "]"});
    first_positional = false;
  }
  for (const auto& p : plugin.parameters) {
    if (p.positional) continue;
    std::string item = p.name;
    if (p.type != VM_PARAM_BOOL) item = cat({item, " ", placeholder(p.type)});
    out += p.required ? cat({" ", item}) : cat({" [", item, "]"});
  }
  return cat({out, " }"});
}

}  // namespace

std::string format_parameter_value(const ParameterValue& value) {
  struct Visitor {
    std::string operator()(double v) const { return format_number(v); }
    std::string operator()(const Vec3& v) const {
      return cat({"<", format_number(v.x), ", ", format_number(v.y), ", ", format_number(v.z), ">"});
    }
    std::string operator()(const Color5& c) const {
      return cat({"rgbft <", format_number(c.red), ", ", format_number(c.green), ", ", format_number(c.blue), ", ",
                  format_number(c.filter), ", ", format_number(c.transmit), ">"});
    }
    std::string operator()(const std::string& s) const { return cat({"\"", s, "\""}); }
    std::string operator()(bool b) const { return b ? "on" : "off"; }
    std::string operator()(const VectorList& l) const { return cat({"{ ", std::to_string(l.size()), " vectors }"}); }
    std::string operator()(const FunctionRef& f) const { return f ? "a function" : "none"; }
    std::string operator()(const ImageRef& i) const { return i ? "an image" : "none"; }
  };
  return std::visit(Visitor{}, value);
}

std::string describe_plugins_text(const PluginCatalog& catalog) {
  if (catalog.plugins.empty()) return "no plugins loaded\n";
  std::string out;
  bool first = true;
  for (const PluginDeclaration* plugin : sorted(catalog)) {
    if (!first) out += '\n';
    first = false;
    out += cat({to_string(plugin->kind), " ", plugin->keyword});
    if (!plugin->summary.empty()) out += cat({": ", plugin->summary});
    out += cat({"\n  file: ", plugin->file, "\n"});
    if (plugin->parameters.empty()) {
      out += "  (no parameters)\n";
      continue;
    }
    // Columns aligned within one plugin, so each block reads as a table.
    std::size_t name_w = 0, type_w = 0, placement_w = 0, default_w = 0;
    for (const auto& p : plugin->parameters) {
      name_w = std::max(name_w, p.name.size());
      type_w = std::max(type_w, std::string_view(to_string(p.type)).size());
      placement_w = std::max(placement_w, placement_text(p).size());
      default_w = std::max(default_w, default_text(p).size());
    }
    for (const auto& p : plugin->parameters) {
      std::string line = cat({"  ", pad(p.name, name_w), "  ", pad(to_string(p.type), type_w), "  ",
                              pad(placement_text(p), placement_w), "  ", pad(default_text(p), default_w)});
      if (!p.description.empty()) line += cat({"  ", p.description});
      while (!line.empty() && line.back() == ' ') line.pop_back();
      out += line;
      out += '\n';
    }
  }
  return out;
}

std::string describe_plugin_markdown(const PluginDeclaration& plugin, int heading_level) {
  const std::string hashes(static_cast<std::size_t>(std::clamp(heading_level, 1, 6)), '#');
  std::string out = cat({hashes, " `", plugin.keyword, "` (", to_string(plugin.kind), ")\n\n"});
  if (!plugin.summary.empty()) out += cat({plugin.summary, "\n\n"});
  out += cat({"```\n", syntax(plugin), "\n```\n\n"});
  if (plugin.parameters.empty()) {
    out += "No parameters.\n\n";
  } else {
    out += "| Parameter | Type | Placement | Default | Description |\n";
    out += "|---|---|---|---|---|\n";
    for (const auto& p : plugin.parameters) {
      const std::string default_cell =
          p.required ? std::string("required") : cat({"`", cell(format_parameter_value(p.default_value)), "`"});
      out += cat({"| `", cell(p.name), "` | ", to_string(p.type), " | ", placement_text(p), " | ", default_cell, " | ",
                  cell(p.description), " |\n"});
    }
    out += "\n";
  }
  out += cat({"Plugin file: `", file_name(plugin.file), "`\n"});
  return out;
}

std::string describe_plugins_markdown(const PluginCatalog& catalog) {
  std::string out =
      "# Plugins\n\n"
      "Generated from the plugins' own declarations; do not edit by hand.\n";
  bool any = false;
  int kind = 0;
  for (const PluginDeclaration* plugin : sorted(catalog)) {
    if (static_cast<int>(plugin->kind) != kind) {
      kind = static_cast<int>(plugin->kind);
      out += cat({"\n## ", kind_heading(plugin->kind), "\n"});
    }
    out += '\n';
    out += describe_plugin_markdown(*plugin, 3);
    any = true;
  }
  if (!any) out += "\nNo plugins are loaded.\n";
  return out;
}

}  // namespace vermeer
