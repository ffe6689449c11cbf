// A plugin that fails, seen from the `vermeer` command: one that throws
// fails the render with its message at the scene position and writes
// nothing; one that crashes takes the process down, but an image already
// on disk is left as it was and no temporary file remains.

#include "process.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using vermeer::cli::run_process;

namespace {

class PluginFailures : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("vermeer-plugin-failure-" + std::string(info->name()) + "-" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  void write(const std::string& name, const std::string& text) { std::ofstream(dir_ / name, std::ios::binary) << text; }
  std::string read(const std::string& name) {
    std::ifstream in(dir_ / name, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  vermeer::cli::ProcessResult vermeer(const std::string& scene) {
    return run_process({VERMEER_EXECUTABLE, "render", "--plugin-path", VERMEER_TEST_PLUGIN_DIR, "--plugin-path",
                        VERMEER_TEST_CRASH_PLUGIN_DIR, "-o", "out.png",
                        "--width", "32", "--height", "24", scene},
                       dir_, std::chrono::seconds(60));
  }
  fs::path dir_;
};

const char* kCamera = "#version 3.7;\ncamera { location -4*z look_at 0 }\nlight_source { <2, 3, -4> rgb 1 }\n";

TEST_F(PluginFailures, AThrowingPluginFailsTheRenderWithItsMessage) {
  write("s.pov", std::string(kCamera) + "test_throw { }\n");
  const auto r = vermeer("s.pov");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("s.pov:4:1: error: test_throw: test_throw refuses to be built"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "out.png"));
}

TEST_F(PluginFailures, ACrashingPluginLeavesTheImageOnDiskAsItWas) {
  write("out.png", "the image of an earlier render");
  write("s.pov", std::string(kCamera) + "test_crash { }\n");
  // Built with AddressSanitizer (the sanitizer job), vermeer would catch
  // the SIGSEGV itself, report it and exit 1; the crash this test is
  // about is the plain one, so the child is told to leave it alone.
  const char* asan = std::getenv("ASAN_OPTIONS");
  const std::string previous = asan ? asan : "";
  setenv("ASAN_OPTIONS", (previous + (previous.empty() ? "" : ":") + "handle_segv=0").c_str(), 1);
  const auto r = vermeer("s.pov");
  if (asan) setenv("ASAN_OPTIONS", previous.c_str(), 1);
  else unsetenv("ASAN_OPTIONS");
  EXPECT_EQ(r.signal, SIGSEGV) << "exit " << r.exit_code << ": " << r.err;
  EXPECT_EQ(read("out.png"), "the image of an earlier render");
  for (const auto& entry : fs::directory_iterator(dir_))
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
}

}  // namespace
