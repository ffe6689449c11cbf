#pragma once
// Turns plugin declarations into documentation: the listing printed by
// `vermeer plugins` and the Markdown pages of docs/plugins/. Both come from
// the descriptors alone (DESIGN-NOTES 4), so the docs cannot drift from
// what the loader accepts.

#include <vermeer/parameters.hpp>
#include <vermeer/plugin_declaration.hpp>

#include <string>

namespace vermeer {

/// A value as it would be written in a scene: 1.5, <1, 2, 3>,
/// rgbft <1, 0, 0, 0, 0>, "text", on/off. Numbers use the shortest text
/// that reads back to the same double.
std::string format_parameter_value(const ParameterValue& value);

/// Every plugin, sorted by kind then keyword: its kind, keyword, summary
/// and file, then one line per parameter with its type, whether it is
/// positional or named, its default (or "required") and its description.
std::string describe_plugins_text(const PluginCatalog& catalog);

/// One plugin as a Markdown section: a heading of the given level (2 is
/// `##`) with the keyword and kind, the summary, a POV-Ray-style syntax
/// line and a parameter table. Names the library by file name only, so
/// generated pages do not depend on where the build tree was.
std::string describe_plugin_markdown(const PluginDeclaration& plugin, int heading_level = 2);

/// A whole Markdown page: a `# Plugins` title, a `##` heading per kind and
/// a `###` section per plugin, sorted like describe_plugins_text.
std::string describe_plugins_markdown(const PluginCatalog& catalog);

}  // namespace vermeer
