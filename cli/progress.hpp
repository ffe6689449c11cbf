#pragma once
// Render progress on stderr: a bar that redraws itself on a terminal,
// plain percentage lines otherwise (logs, CI), nothing when quiet.

#include <atomic>
#include <mutex>

namespace vermeer::cli {

class ProgressReporter {
 public:
  enum class Style { Bar, Lines, Silent };
  explicit ProgressReporter(Style style) : style_(style) {}
  /// Style::Bar when stderr is a terminal, else Style::Lines.
  static Style style_for_stderr(bool quiet);

  /// Thread-safe; fraction in [0,1]. Prints only when the shown value changes.
  void update(double fraction);
  /// Ends the bar's line.
  void finish();

 private:
  Style style_;
  std::mutex mutex_;
  int shown_ = -1;
};

}  // namespace vermeer::cli
