#pragma once
// Where a value came from in the scene text. Every value of the scene
// description carries one, so any later error can point at the text.

#include <string>

namespace vermeer {

struct SourceLocation {
  std::string file;  ///< as the user named it (or as found on the library path)
  int line = 0;      ///< 1-based; 0 when the value has no source (a default)
  int column = 0;    ///< 1-based

  bool known() const { return line > 0; }
  friend bool operator==(const SourceLocation&, const SourceLocation&) = default;
};

/// "file:line:column" (or "file" / "<default>" when less is known).
inline std::string to_string(const SourceLocation& where) {
  if (where.file.empty()) return "<default>";
  if (!where.known()) return where.file;
  return where.file + ":" + std::to_string(where.line) + ":" + std::to_string(where.column);
}

}  // namespace vermeer
