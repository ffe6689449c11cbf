#pragma once
// Where evaluation errors and warnings go. An error is thrown as
// EvalFailure carrying a complete Diagnostic (position, source line, and
// the include/macro stack innermost first); the first one stops the load.

#include <vermeer/lang/diagnostic.hpp>

#include "source_files.hpp"

#include <map>
#include <string>
#include <vector>

namespace vermeer::lang {

struct EvalFailure {
  Diagnostic diagnostic;
};

class Reporter {
 public:
  explicit Reporter(const SourceFiles& files) : files_(files) {}

  [[noreturn]] void fail(const SourceLocation& where, const std::string& message) const {
    throw EvalFailure{make(Severity::Error, where, message)};
  }
  void warn(const SourceLocation& where, const std::string& message) {
    diagnostics.push_back(make(Severity::Warning, where, message));
  }
  /// Real POV-Ray syntax that is not rendered yet: one warning per kind,
  /// with the first position and the count, emitted by flush_unsupported().
  void unsupported(const std::string& what, const SourceLocation& where) {
    auto [it, inserted] = unsupported_.try_emplace(what, Unsupported{where, 0, diagnostics.size()});
    ++it->second.count;
    if (inserted) diagnostics.push_back(make(Severity::Warning, where, ""));
    diagnostics[it->second.index].message =
        what + " is not rendered yet; ignored (" + std::to_string(it->second.count) +
        (it->second.count == 1 ? " use)" : " uses)");
  }

  Diagnostic make(Severity severity, const SourceLocation& where, const std::string& message) const {
    Diagnostic d;
    d.severity = severity;
    d.message = message;
    d.where = where;
    d.source_line = files_.line_text(where.file, where.line);
    // A runaway recursion has a stack of thousands of calls: the ten
    // innermost and the ten outermost tell the story.
    constexpr std::size_t kShown = 10;
    std::size_t i = 0;
    for (auto it = stack.rbegin(); it != stack.rend(); ++it, ++i) {
      if (stack.size() > 2 * kShown && i == kShown) {
        d.stack.push_back({"... " + std::to_string(stack.size() - 2 * kShown) + " more calls ...", *it->where});
        it += static_cast<long>(stack.size() - 2 * kShown - 1);
        i += stack.size() - 2 * kShown - 1;
        continue;
      }
      d.stack.push_back({it->what(), *it->where});
    }
    return d;
  }

  /// An include or a macro or function call being run: its text is made
  /// only when a diagnostic shows it (a macro-heavy scene makes millions of
  /// calls and no diagnostic). The pointers are to the syntax tree and the
  /// macro being run, which outlive the frame.
  struct Frame {
    const char* before;
    const std::string* name;  ///< null for an include
    const char* after;
    const SourceLocation* where;
    std::string what() const { return name ? before + *name + after : std::string(before); }
  };
  std::vector<Diagnostic> diagnostics;
  std::vector<Frame> stack;  ///< outermost first

 private:
  struct Unsupported {
    SourceLocation first;
    int count = 0;
    std::size_t index = 0;
  };
  const SourceFiles& files_;
  std::map<std::string, Unsupported> unsupported_;
};

}  // namespace vermeer::lang
