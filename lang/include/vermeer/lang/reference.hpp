#pragma once
// The language reference (docs/language.md), generated from the keyword
// table and the plugins' declarations, so it cannot drift from the code.

#include <vermeer/plugin_declaration.hpp>

#include <string>

namespace vermeer::lang {

/// docs/language.md: every reserved word with its status (works / partial /
/// parsed only). A keyword a plugin provides is listed as working, with the
/// plugin named.
std::string language_reference_markdown(const PluginCatalog* plugins);

}  // namespace vermeer::lang
