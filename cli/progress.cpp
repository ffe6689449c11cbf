#include "progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace vermeer::cli {

ProgressReporter::Style ProgressReporter::style_for_stderr(bool quiet) {
  if (quiet) return Style::Silent;
  return isatty(STDERR_FILENO) ? Style::Bar : Style::Lines;
}

void ProgressReporter::update(double fraction) {
  if (style_ == Style::Silent) return;
  const int percent = static_cast<int>(std::clamp(fraction, 0.0, 1.0) * 100.0);
  std::lock_guard lock(mutex_);
  if (style_ == Style::Bar) {
    if (percent == shown_) return;
    shown_ = percent;
    constexpr int kWidth = 40;
    const int filled = percent * kWidth / 100;
    std::fprintf(stderr, "\rRendering [%.*s%*s] %3d%%", filled, "########################################",
                 kWidth - filled, "", percent);
    std::fflush(stderr);
  } else {
    // Lines: one per 10%, so a log stays short.
    const int step = percent / 10 * 10;
    if (step <= shown_) return;
    shown_ = step;
    std::fprintf(stderr, "Rendering: %d%%\n", step);
  }
}

void ProgressReporter::finish() {
  if (style_ == Style::Bar && shown_ >= 0) std::fprintf(stderr, "\n");
}

}  // namespace vermeer::cli
