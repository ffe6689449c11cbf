#pragma once
// Runs a program as a child process for end-to-end tests: its exit code,
// what it printed, and whether it had to be killed for taking too long.

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

namespace vermeer::test_support {

struct ProcessResult {
  int exit_code = -1;   ///< -1 when it did not exit normally
  int signal = 0;       ///< the signal that ended it, if one did
  bool timed_out = false;
  std::string out;
  std::string err;
};

ProcessResult run_process(const std::vector<std::string>& argv,
                          const std::filesystem::path& working_directory = {},
                          std::chrono::seconds timeout = std::chrono::seconds(120));

}  // namespace vermeer::test_support
