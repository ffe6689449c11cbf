#include <vermeer/lang/diagnostic.hpp>

namespace vermeer::lang {

std::string format(const Diagnostic& d) {
  const char* severity = d.severity == Severity::Error ? "error" : d.severity == Severity::Warning ? "warning" : "note";
  std::string out = to_string(d.where) + ": " + severity + ": " + d.message + "\n";
  if (!d.source_line.empty() && d.where.known()) {
    // The line, then a caret under the column; tabs are kept so the caret
    // lines up in a terminal.
    out += "    " + d.source_line + "\n    ";
    const std::size_t column = static_cast<std::size_t>(d.where.column > 0 ? d.where.column - 1 : 0);
    for (std::size_t i = 0; i < column && i < d.source_line.size(); ++i)
      out += d.source_line[i] == '\t' ? '\t' : ' ';
    for (std::size_t i = d.source_line.size(); i < column; ++i) out += ' ';
    out += "^\n";
  }
  for (const auto& frame : d.stack) out += to_string(frame.where) + ": note: " + frame.what + "\n";
  return out;
}

}  // namespace vermeer::lang
