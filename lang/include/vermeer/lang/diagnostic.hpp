#pragma once
// Errors are values (DESIGN-NOTES 8): a diagnostic carries its position
// and the chain of includes and macro calls that led there.

#include <vermeer/source_location.hpp>

#include <string>
#include <vector>

namespace vermeer::lang {

enum class Severity { Error, Warning, Note };

struct StackFrame {
  std::string what;      ///< "included from", "in macro 'Foo' called from"
  SourceLocation where;
};

struct Diagnostic {
  Severity severity = Severity::Error;
  std::string message;   ///< no position, no "error:" prefix
  SourceLocation where;
  std::string source_line;         ///< the text of where.line, for the caret display
  std::vector<StackFrame> stack;   ///< innermost first
};

/// The display form:
///   scene.pov:3:14: error: expected a float after 'phong', found '}'
///       finish { phong }
///                      ^
///   scene.pov:10:1: note: included from here
std::string format(const Diagnostic& d);

}  // namespace vermeer::lang
