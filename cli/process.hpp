#pragma once
// Runs a program as a child process: its exit code, what it printed, how
// long it took, its peak memory, and whether it had to be killed for taking
// too long. Used by `vermeer compare` (to time POV-Ray and vermeer alike)
// and by the end-to-end tests.

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

namespace vermeer::cli {

struct ProcessResult {
  int exit_code = -1;   ///< -1 when it did not exit normally
  int signal = 0;       ///< the signal that ended it, if one did
  bool timed_out = false;
  std::string out;
  std::string err;
  double wall_seconds = 0;
  long peak_memory_kib = 0;  ///< the child's maximum resident set size
};

ProcessResult run_process(const std::vector<std::string>& argv,
                          const std::filesystem::path& working_directory = {},
                          std::chrono::seconds timeout = std::chrono::seconds(120));

}  // namespace vermeer::cli
