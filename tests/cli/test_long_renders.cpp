// Long renders end to end: a real signal to a real `vermeer` process
// stops it with a partial image and a render state, `+C` / `--resume`
// finishes it to exactly the uninterrupted image; partial renders
// (+SR/+ER/+SC/+EC) and animations (+KFI/+KFF/..., numbered files) behave
// as POV-Ray's.

#include "compare/image_metrics.hpp"
#include "process.hpp"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

namespace fs = std::filesystem;
using vermeer::cli::ProcessResult;
using vermeer::cli::run_process;

namespace {

// Slow enough on one thread (area light, reflections, antialiasing) that
// a signal sent at 10 % arrives long before the end.
const char* kSlowScene = R"(#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 3, -8> look_at 0 }
light_source { <4, 8, -4> rgb 1 area_light 4*x, 4*z, 6, 6 adaptive 1 jitter }
plane { y, -1 pigment { checker rgb 1 rgb 0.2 } }
#for (I, -4, 4) #for (J, -2, 4)
  sphere { <I, 0, J>, 0.4 pigment { rgb <0.8, 0.4, 0.2> } finish { reflection 0.3 } }
#end #end
)";

class LongRenders : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = info->name();
    for (char& c : name) c = c == '/' ? '_' : c;
    dir_ = fs::temp_directory_path() / ("vermeer-long-" + name + "-" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }
  static std::string read(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  ProcessResult vermeer(std::vector<std::string> args) {
    args.insert(args.begin(), VERMEER_EXECUTABLE);
    return run_process(args, dir_, std::chrono::seconds(120));
  }

  /// Starts vermeer, waits until its progress shows `percent`, sends
  /// `signal`, and returns the exit code and what it printed.
  std::pair<int, std::string> interrupt_at(std::vector<std::string> args, const std::string& percent, int signal) {
    args.insert(args.begin(), VERMEER_EXECUTABLE);
    const fs::path err = dir_ / "interrupted.err";
    const pid_t pid = fork();
    if (pid == 0) {
      const int fd = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      dup2(fd, STDERR_FILENO);
      if (chdir(dir_.c_str()) != 0) _exit(127);
      std::vector<char*> argv;
      for (auto& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      execv(argv[0], argv.data());
      _exit(127);
    }
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    bool sent = false;
    int status = 0;
    while (true) {
      if (waitpid(pid, &status, WNOHANG) == pid) break;
      if (!sent && read(err).find("Rendering: " + percent) != std::string::npos) {
        kill(pid, signal);
        sent = true;
      }
      if (std::chrono::steady_clock::now() > deadline) {
        kill(pid, SIGKILL);
        waitpid(pid, &status, 0);
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    EXPECT_TRUE(sent) << read(err);
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read(err)};
  }

  fs::path dir_;
};

struct ResumeCase {
  const char* name;
  std::vector<std::string> switches;
  int signal;
};

class Resume : public LongRenders, public ::testing::WithParamInterface<ResumeCase> {};

TEST_P(Resume, AnInterruptedRenderFinishesToTheUninterruptedImage) {
  write("slow.pov", kSlowScene);
  std::vector<std::string> base = GetParam().switches;
  base.insert(base.end(), {"+W200", "+H150", "+WT1", "+FN16", "slow.pov"});
  auto with = [&](std::vector<std::string> more) {
    std::vector<std::string> a = base;
    a.insert(a.end(), more.begin(), more.end());
    return a;
  };
  const auto whole = vermeer(with({"+Owhole.png"}));
  ASSERT_EQ(whole.exit_code, 0) << whole.err;

  const auto [code, err] = interrupt_at(with({"+Oimage.png"}), "10%", GetParam().signal);
  EXPECT_EQ(code, 130) << err;
  EXPECT_NE(err.find("interrupted after"), std::string::npos) << err;
  ASSERT_TRUE(fs::exists(dir_ / "image.png.state")) << err;
  // The partial image is there, and it is not the finished one.
  ASSERT_TRUE(fs::exists(dir_ / "image.png"));
  EXPECT_NE(read(dir_ / "image.png"), read(dir_ / "whole.png"));
  EXPECT_FALSE(fs::exists(dir_ / "image.png.tmp"));

  const bool long_form = std::string(GetParam().name) == "spp";
  const auto resumed = vermeer(with({"+Oimage.png", long_form ? "--resume" : "+C"}));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("resuming image.png"), std::string::npos) << resumed.err;
  EXPECT_FALSE(fs::exists(dir_ / "image.png.state"));  // finished: nothing left to continue
  EXPECT_EQ(read(dir_ / "image.png"), read(dir_ / "whole.png")) << "the resumed image differs";
}

INSTANTIATE_TEST_SUITE_P(
    Sampling, Resume,
    ::testing::Values(ResumeCase{"centres", {}, SIGTERM}, ResumeCase{"method1", {"+A0.1"}, SIGINT},
                      ResumeCase{"method2", {"+A0.1", "+AM2"}, SIGTERM},
                      ResumeCase{"spp", {"render", "--spp", "4"}, SIGINT}),
    [](const auto& info) { return std::string(info.param.name); });

TEST_F(LongRenders, ResumeRefusesTheStateOfAnotherScene) {
  write("slow.pov", kSlowScene);
  const auto [code, err] = interrupt_at({"+W200", "+H150", "+WT1", "slow.pov"}, "10%", SIGTERM);
  ASSERT_EQ(code, 130) << err;
  write("slow.pov", std::string(kSlowScene) + "sphere { <0, 2, 0>, 0.5 pigment { rgb 1 } }\n");
  const auto r = vermeer({"+W200", "+H150", "+C", "slow.pov"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("belongs to another scene or other settings"), std::string::npos) << r.err;
  // Another size is other settings too.
  write("slow.pov", kSlowScene);
  const auto other_size = vermeer({"+W100", "+H150", "+C", "slow.pov"});
  EXPECT_EQ(other_size.exit_code, 2) << other_size.err;
  EXPECT_TRUE(fs::exists(dir_ / "slow.png.state"));  // refused, not removed
}

TEST_F(LongRenders, ResumeWithoutAStateRendersFromTheStart) {
  write("s.pov", "#version 3.7; camera { location -3*z look_at 0 } light_source { <1, 2, -3> rgb 1 } sphere { 0, 1 pigment { rgb 1 } }\n");
  const auto r = vermeer({"+W40", "+H30", "+C", "s.pov"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("rendering from the start"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(dir_ / "s.png"));
}

const char* kStillScene = R"(#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 1, -4> look_at 0 }
light_source { <3, 4, -5> rgb 1 }
sphere { 0, 1 pigment { checker rgb 1 rgb <0.2, 0.3, 0.8> scale 0.3 } finish { phong 0.6 } }
plane { y, -1 pigment { rgb 0.7 } }
)";

TEST_F(LongRenders, PartialRendersMatchPovRaysRowsAndColumns) {
  // +SR/+ER/+SC/+EC select POV-Ray's rows and columns (fractions below 1,
  // 1-based numbers otherwise); the rest of the image is black.
  write("s.pov", kStillScene);
  const std::vector<std::string> region = {"+SR0.25", "+ER90", "+SC20", "+EC0.5", "+W160", "+H120", "-J", "+A0.2"};
  std::vector<std::string> ours = region, theirs = region;
  ours.insert(ours.end(), {"+Oours.png", "s.pov"});
  theirs.insert(theirs.begin(), "povray");
  theirs.insert(theirs.end(), {"+Otheirs.png", "-D", "+Is.pov"});
  const auto a = vermeer(ours);
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const auto b = run_process(theirs, dir_, std::chrono::seconds(120));
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const auto mine = vermeer::compare::read_rgb_image(dir_ / "ours.png");
  const auto povray = vermeer::compare::read_rgb_image(dir_ / "theirs.png");
  ASSERT_EQ(mine.width, 160);
  ASSERT_EQ(mine.height, 120);
  auto at = [](const vermeer::compare::RgbImage& im, int x, int y) {
    return im.at(x, y, 0) + im.at(x, y, 1) + im.at(x, y, 2);
  };
  // Rendered: rows 30..89, columns 19..79 (0-based); black around them.
  for (int y = 0; y < 120; ++y)
    for (int x = 0; x < 160; ++x) {
      const bool inside = y >= 30 && y < 90 && x >= 19 && x < 80;
      if (!inside) {
        ASSERT_EQ(at(mine, x, y), 0.0f) << x << "," << y;
        ASSERT_EQ(at(povray, x, y), 0.0f) << x << "," << y;
      } else {
        ASSERT_GT(at(mine, x, y), 0.0f) << x << "," << y;
      }
    }
  EXPECT_GT(vermeer::compare::psnr(mine, povray), 40.0);
}

TEST_F(LongRenders, StripsRenderedApartMakeTheWholeImage) {
  write("s.pov", kStillScene);
  const std::vector<std::string> common = {"+W96", "+H64", "+A0.1", "+FN16", "s.pov"};
  auto run = [&](std::vector<std::string> extra) {
    extra.insert(extra.end(), common.begin(), common.end());
    const auto r = vermeer(extra);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return vermeer::compare::read_rgb_image(dir_ / "out.png");
  };
  const auto whole = run({"+Oout.png"});
  const auto top = run({"+Oout.png", "+SR1", "+ER20"});
  const auto bottom = run({"+Oout.png", "+SR21", "+ER64"});
  for (size_t i = 0; i < whole.values.size(); ++i) {
    const bool in_top = i / 3 / static_cast<size_t>(whole.width) < 20;
    ASSERT_EQ(whole.values[i], (in_top ? top : bottom).values[i]) << i;
    ASSERT_EQ((in_top ? bottom : top).values[i], 0.0f) << i;
  }
}

TEST_F(LongRenders, AnEmptyRegionIsAUsageError) {
  write("s.pov", kStillScene);
  const auto r = vermeer({"+W40", "+H30", "+SR20", "+ER10", "s.pov"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("select no pixel"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "s.png"));
}

const char* kAnimatedScene = R"(#version 3.7;
global_settings { assumed_gamma 1 }
#debug concat("frame ", str(frame_number, 0, 0), " clock ", str(clock, 0, 3), " of ", str(initial_frame, 0, 0), "-", str(final_frame, 0, 0), "\n")
camera { location <0, 0, -4> look_at 0 }
light_source { <3, 4, -5> rgb 1 }
sphere { <-1 + 2 * clock, 0, 0>, 0.5 pigment { rgb 1 } }
)";

TEST_F(LongRenders, AnimationsWriteNumberedFramesAsPovRayNamesThem) {
  write("a.pov", kAnimatedScene);
  const auto r = vermeer({"+W32", "+H24", "+KFI1", "+KFF10", "a.pov"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("frame 1 clock 0.000 of 1-10"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("frame 4 clock 0.333 of 1-10"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("frame 10 clock 1.000 of 1-10"), std::string::npos) << r.err;
  for (int f = 1; f <= 10; ++f) {
    char name[16];
    std::snprintf(name, sizeof name, "a%02d.png", f);
    EXPECT_TRUE(fs::exists(dir_ / name)) << name;
  }
  EXPECT_FALSE(fs::exists(dir_ / "a.png"));
  EXPECT_NE(read(dir_ / "a01.png"), read(dir_ / "a10.png"));  // the sphere moved

  // POV-Ray names the frames of the same animation the same way.
  const auto p = run_process({"povray", "+Ia.pov", "+Opov.png", "+W8", "+H6", "-D", "+KFI1", "+KFF10"}, dir_,
                             std::chrono::seconds(120));
  ASSERT_EQ(p.exit_code, 0) << p.err;
  EXPECT_TRUE(fs::exists(dir_ / "pov01.png"));
  EXPECT_TRUE(fs::exists(dir_ / "pov10.png"));
}

TEST_F(LongRenders, SubsetsCyclicAnimationsAndTheClockSwitch) {
  write("a.pov", kAnimatedScene);
  // A subset renders only its frames; a cyclic animation stops one step
  // short of the final clock.
  const auto subset = vermeer({"+W16", "+H12", "+KFI0", "+KFF4", "+SF2", "+EF3", "+KC", "+Ocyc.png", "a.pov"});
  ASSERT_EQ(subset.exit_code, 0) << subset.err;
  EXPECT_FALSE(fs::exists(dir_ / "cyc1.png"));
  EXPECT_TRUE(fs::exists(dir_ / "cyc2.png"));
  EXPECT_TRUE(fs::exists(dir_ / "cyc3.png"));
  EXPECT_FALSE(fs::exists(dir_ / "cyc4.png"));
  EXPECT_NE(subset.err.find("frame 3 clock 0.600 of 0-5"), std::string::npos) << subset.err;
  // +K sets the clock of a single image, which is not numbered.
  const auto still = vermeer({"+W16", "+H12", "+K0.25", "+Ostill.png", "a.pov"});
  ASSERT_EQ(still.exit_code, 0) << still.err;
  EXPECT_NE(still.err.find("frame 0 clock 0.250"), std::string::npos) << still.err;
  EXPECT_TRUE(fs::exists(dir_ / "still.png"));
}

TEST_F(LongRenders, ResumingAnAnimationSkipsTheFramesAlreadyWritten) {
  write("a.pov", kAnimatedScene);
  ASSERT_EQ(vermeer({"+W16", "+H12", "+KFF3", "a.pov"}).exit_code, 0);
  const auto again = vermeer({"+W16", "+H12", "+KFF3", "+C", "a.pov"});
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.err.find("a3.png is already rendered; skipped"), std::string::npos) << again.err;
  EXPECT_EQ(again.err.find("frame 1 clock"), std::string::npos) << "a frame was parsed again: " << again.err;
}

}  // namespace
