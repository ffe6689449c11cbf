#pragma once
// Printing errors the way the language prints its own: file:line:column,
// the source line and a caret.

#include <vermeer/source_location.hpp>

#include <string>

namespace vermeer::cli {

/// "file:line:column: error: message" with the source line and a caret
/// when the position is known; "vermeer: error: message" otherwise.
std::string format_error(const std::string& message, const SourceLocation& where);

void print_warning(const std::string& message);

}  // namespace vermeer::cli
