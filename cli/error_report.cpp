#include "error_report.hpp"

#include <vermeer/lang/diagnostic.hpp>

#include <cstdio>
#include <fstream>

namespace vermeer::cli {
namespace {

std::string read_line(const std::string& file, int number) {
  std::ifstream in(file);
  std::string line;
  for (int i = 0; i < number && std::getline(in, line); ++i) {
  }
  return in ? line : std::string{};
}

}  // namespace

std::string format_error(const std::string& message, const SourceLocation& where) {
  if (!where.known()) return "vermeer: error: " + message + "\n";
  lang::Diagnostic d;
  d.severity = lang::Severity::Error;
  d.message = message;
  d.where = where;
  d.source_line = read_line(where.file, where.line);
  return lang::format(d);
}

void print_warning(const std::string& message) { std::fprintf(stderr, "vermeer: warning: %s\n", message.c_str()); }

}  // namespace vermeer::cli
