// `mpirun -np N vermeer …` on one machine (--oversubscribe): every rank
// renders units drawn from rank 0's queue, rank 0 writes the image, and
// the file is byte for byte the single-process render's, for N = 1, 2, 4;
// an animation's frames are spread over the ranks and equal the
// single-process frames; a scene error stops every rank, with one message;
// a rank killed mid-render loses only the tiles it had, and +C finishes
// the image from rank 0's render state, byte for byte.

#include "process.hpp"

#include <vermeer/sanitizers.hpp>

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using vermeer::cli::ProcessResult;
using vermeer::cli::run_process;

namespace {

const char* kScene = R"(#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 2, -6> look_at 0 }
light_source { <4, 8, -4> rgb 1 area_light 2*x, 2*z, 3, 3 }
plane { y, -1 pigment { checker rgb 1 rgb 0.2 } }
#for (I, -2, 2)
  sphere { <I * 1.1, 0, 0>, 0.5 pigment { rgb <0.8, 0.4, 0.2> } finish { reflection 0.3 phong 0.5 } }
#end
sphere { <0, 0.5 + clock, 1.5>, 0.4 pigment { rgb <0.2, 0.4, 0.9> } }
)";

class Cluster : public ::testing::Test {
 protected:
  void SetUp() override {
    // Under AddressSanitizer the ranks run without its leak checker: Open
    // MPI never frees what MPI_Init allocates, and the stacks of those
    // blocks end in its unloaded plug-in components (frames the checker
    // names "<unknown module>"), so no suppression can match them. The
    // programs the ranks run are leak-checked by every other test.
    if constexpr (vermeer::kAddressSanitizer) setenv("LSAN_OPTIONS", "detect_leaks=0", 1);
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = info->name();
    for (char& c : name) c = c == '/' ? '_' : c;
    dir_ = fs::temp_directory_path() / ("vermeer-cluster-" + name + "-" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ofstream(dir_ / "s.pov") << kScene;
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string read(const std::string& name) {
    std::ifstream in(dir_ / name, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  ProcessResult vermeer(std::vector<std::string> args) {
    args.insert(args.begin(), VERMEER_EXECUTABLE);
    return run_process(args, dir_, std::chrono::seconds(300));
  }
  ProcessResult mpirun(int ranks, std::vector<std::string> args) {
    std::vector<std::string> all = {VERMEER_MPIRUN, "--oversubscribe", "-np", std::to_string(ranks)};
    if (geteuid() == 0) all.insert(all.begin() + 1, "--allow-run-as-root");  // CI runs as root
    all.push_back(VERMEER_EXECUTABLE);
    all.insert(all.end(), args.begin(), args.end());
    return run_process(all, dir_, std::chrono::seconds(300));
  }
  fs::path dir_;
};

TEST_F(Cluster, EveryRankCountGivesTheSingleProcessImageByteForByte) {
  for (const std::vector<std::string>& sampling : {std::vector<std::string>{"+A0.1"}, {"+A0.1", "+AM2"}}) {
    std::vector<std::string> common = sampling;
    common.insert(common.end(), {"+W120", "+H90", "+WT1", "+FN16", "s.pov"});
    auto with = [&](const std::string& out) {
      std::vector<std::string> a = common;
      a.push_back("+O" + out);
      return a;
    };
    const auto single = vermeer(with("single.png"));
    ASSERT_EQ(single.exit_code, 0) << single.err;
    for (int ranks : {1, 2, 4}) {
      const std::string out = "ranks" + std::to_string(ranks) + ".png";
      const auto r = mpirun(ranks, with(out));
      ASSERT_EQ(r.exit_code, 0) << r.err;
      EXPECT_TRUE(read(out) == read("single.png")) << ranks << " ranks, " << sampling.back() << " differ";
    }
  }
}

TEST_F(Cluster, AnAnimationsFramesAreSharedOutAndEqualTheSingleProcessFrames) {
  const auto single = vermeer({"+W48", "+H36", "+KFF5", "+FN16", "+Oone.png", "s.pov"});
  ASSERT_EQ(single.exit_code, 0) << single.err;
  const auto r = mpirun(2, {"+W48", "+H36", "+KFF5", "+FN16", "+Otwo.png", "s.pov"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (int f = 1; f <= 5; ++f) {
    const std::string ours = read("two" + std::to_string(f) + ".png");
    EXPECT_FALSE(ours.empty()) << "frame " << f << " missing";
    EXPECT_TRUE(ours == read("one" + std::to_string(f) + ".png")) << "frame " << f << " differs";
  }
  // Two frames over four ranks: each frame's tiles are shared instead.
  ASSERT_EQ(vermeer({"+W48", "+H36", "+KFF2", "+FN16", "+Osolo.png", "s.pov"}).exit_code, 0);
  const auto shared = mpirun(4, {"+W48", "+H36", "+KFF2", "+FN16", "+Ofour.png", "s.pov"});
  ASSERT_EQ(shared.exit_code, 0) << shared.err;
  EXPECT_TRUE(read("four1.png") == read("solo1.png"));
  EXPECT_TRUE(read("four2.png") == read("solo2.png"));
  EXPECT_FALSE(read("four2.png") == read("four1.png"));  // the clock moved the sphere
}

TEST_F(Cluster, ASceneErrorStopsEveryRankWithOneMessage) {
  std::ofstream(dir_ / "bad.pov") << "#version 3.7;\nsphere { 0, Undeclared }\n";
  const auto r = mpirun(3, {"+W16", "+H12", "bad.pov"});
  EXPECT_NE(r.exit_code, 0) << r.err;
  const std::string message = "bad.pov:2:13: error: undeclared identifier 'Undeclared'";
  const size_t first = r.err.find(message);
  ASSERT_NE(first, std::string::npos) << r.err;
  EXPECT_EQ(r.err.find(message, first + 1), std::string::npos) << "printed more than once:\n" << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "bad.png"));
}

// A slower frame (about 3 s of one core): an area light's 24 x 24 grid.
const char* kSlowScene = R"(#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 2, -6> look_at 0 }
light_source { <4, 8, -4> rgb 1 area_light 2*x, 2*z, 24, 24 }
plane { y, -1 pigment { checker rgb 1 rgb 0.2 } }
#for (I, -2, 2)
  sphere { <I * 1.1, 0, 0>, 0.5 pigment { rgb <0.8, 0.4, 0.2> } finish { reflection 0.3 phong 0.5 } }
#end
)";

TEST_F(Cluster, ARankThatDiesLosesOnlyItsTilesAndResumeFinishesTheImage) {
  std::ofstream(dir_ / "slow.pov") << kSlowScene;
  const std::vector<std::string> settings = {"+A0.0", "+W480", "+H360", "+WT1", "+FN16", "slow.pov"};
  auto with = [&](std::vector<std::string> a, const std::string& out) {
    a.insert(a.end(), settings.begin(), settings.end());
    a.push_back("+O" + out);
    return a;
  };
  ASSERT_EQ(vermeer(with({"render", "-q"}, "whole.png")).exit_code, 0);

  // Three ranks, rank 0 writing its render state every 0.3 s; once the
  // first is written, rank 1 is killed (SIGKILL: it leaves nothing behind).
  // Its process is found by its MPI rank and its working directory.
  std::string command = std::string(VERMEER_MPIRUN) + (geteuid() == 0 ? " --allow-run-as-root" : "") +
                        " --oversubscribe -np 3 " + VERMEER_EXECUTABLE + " render --state-seconds 0.3";
  for (const std::string& a : settings) command += " " + a;
  command += " +Oout.png 2> mpirun.err &";
  const std::string script = command + R"sh(
job=$!
for i in $(seq 1200); do [ -f out.png.state ] && break; sleep 0.05; done
here=$(pwd -P)
for p in $(pgrep -f "render --state-seconds"); do
  if [ "$(readlink /proc/$p/cwd)" = "$here" ] && tr '\0' '\n' < /proc/$p/environ 2>/dev/null | grep -qx OMPI_COMM_WORLD_RANK=1; then
    kill -9 $p && echo killed
  fi
done
wait $job
echo "mpirun exit $?"
)sh";
  const auto run = run_process({"bash", "-c", script}, dir_, std::chrono::seconds(300));
  ASSERT_NE(run.out.find("killed"), std::string::npos) << run.out << read("mpirun.err");
  EXPECT_EQ(run.out.find("mpirun exit 0"), std::string::npos) << "the job went on without its rank";
  ASSERT_TRUE(fs::exists(dir_ / "out.png.state")) << read("mpirun.err");
  fs::copy_file(dir_ / "out.png.state", dir_ / "kept.state");

  // On one machine: only the missing tiles, and exactly the whole image.
  const auto resumed = vermeer(with({"render", "+C"}, "out.png"));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  int finished = -1, all = -1;
  const size_t at = resumed.err.find("vermeer: resuming out.png: ");
  ASSERT_NE(at, std::string::npos) << resumed.err;
  ASSERT_EQ(std::sscanf(resumed.err.c_str() + at, "vermeer: resuming out.png: %d of %d tiles", &finished, &all), 2);
  EXPECT_GT(finished, 0);
  EXPECT_LT(finished, all);
  EXPECT_TRUE(read("out.png") == read("whole.png")) << "the resumed image differs from the uninterrupted one";
  EXPECT_FALSE(fs::exists(dir_ / "out.png.state"));

  // Or on the cluster again, from the same state.
  fs::remove(dir_ / "out.png");
  fs::copy_file(dir_ / "kept.state", dir_ / "out.png.state");
  const auto again = mpirun(2, with({"render", "+C", "-q"}, "out.png"));
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_TRUE(read("out.png") == read("whole.png")) << "resumed on 2 ranks, the image differs";
  EXPECT_FALSE(fs::exists(dir_ / "out.png.state"));
}

}  // namespace
