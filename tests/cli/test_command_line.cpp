// The `vermeer` command end to end: exit codes, output files, messages.

#include "compare/image_metrics.hpp"
#include "process.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <sstream>

namespace fs = std::filesystem;
using vermeer::cli::ProcessResult;
using vermeer::cli::run_process;

namespace {

class CommandLine : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("vermeer-cli-" + std::string(info->name()) + "-" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    // `vermeer compare` keeps POV-Ray's renders in the user's cache; a
    // test keeps its own, so runs never see each other's.
    setenv("XDG_CACHE_HOME", (dir_ / "cache").c_str(), 1);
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
    return run_process(args, dir_, std::chrono::seconds(60));
  }

  fs::path dir_;
};

const char* kValidScene = R"(#include "colors.inc"
camera { location <0, 0, -3> look_at 0 }
light_source { <2, 3, -4> color White }
sphere { 0, 1 pigment { color Red } finish { phong 0.5 } }
)";

}  // namespace

TEST_F(CommandLine, NoArgumentsIsAUsageError) {
  const auto r = vermeer({});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no scene file"), std::string::npos) << r.err;
}

TEST_F(CommandLine, BadSwitchValueIsAUsageError) {
  write("s.pov", kValidScene);
  const auto r = vermeer({"+Wbig", "s.pov"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("invalid number 'big' for +W"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "s.png"));
}

TEST_F(CommandLine, UnknownSubcommandOptionIsAUsageError) {
  const auto r = vermeer({"render"});
  EXPECT_EQ(r.exit_code, 2);
}

TEST_F(CommandLine, RendersAPngOfTheRequestedSize) {
  write("s.pov", kValidScene);
  const auto r = vermeer({"+Is.pov", "+Oout.png", "+W40", "+H30", "-D"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto image = vermeer::compare::read_rgb_image(dir_ / "out.png");
  EXPECT_EQ(image.width, 40);
  EXPECT_EQ(image.height, 30);
  // The sphere is red in the middle, the background black in the corner.
  EXPECT_GT(image.at(20, 15, 0), 0.3f);
  EXPECT_LT(image.at(20, 15, 1), 0.2f);
  EXPECT_EQ(image.at(0, 0, 0), 0.0f);
  EXPECT_NE(r.err.find("Render statistics"), std::string::npos) << r.err;
}

TEST_F(CommandLine, OutputNameDefaultsToTheSceneName) {
  write("ball.pov", kValidScene);
  const auto r = vermeer({"ball.pov", "+W8", "+H8"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir_ / "ball.png"));
}

TEST_F(CommandLine, RenderSubcommandWithStatsJson) {
  write("s.pov", kValidScene);
  const auto r = vermeer({"render", "s.pov", "-o", "x.png", "--width", "16", "--height", "12", "--threads", "2",
                          "--stats", "stats.json", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir_ / "x.png"));
  EXPECT_EQ(r.err.find("Render statistics"), std::string::npos) << "--quiet printed a summary";
  const auto stats = nlohmann::json::parse(read(dir_ / "stats.json"));
  EXPECT_EQ(stats["width"], 16);
  EXPECT_EQ(stats["height"], 12);
  EXPECT_EQ(stats["threads"], 2);
  // Without antialiasing: one camera ray per pixel.
  EXPECT_EQ(stats["rays"]["camera"], 16 * 12);
  EXPECT_EQ(stats["rays"]["reflection"], 0);
  EXPECT_GT(stats["rays"]["shadow"].get<int>(), 0);
  EXPECT_TRUE(stats["seconds"].contains("parse"));
  EXPECT_TRUE(stats["seconds"].contains("render"));
}

TEST_F(CommandLine, SamplesPerPixelTakesASquareCount) {
  write("s.pov", kValidScene);
  const auto r = vermeer({"render", "s.pov", "-o", "x.png", "--width", "16", "--height", "12", "--spp", "4",
                          "--stats", "stats.json", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto stats = nlohmann::json::parse(read(dir_ / "stats.json"));
  EXPECT_EQ(stats["rays"]["camera"], 4 * 16 * 12);
  const auto bad = vermeer({"render", "s.pov", "-o", "y.png", "--spp", "5"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--spp must be a square number"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir_ / "y.png"));
}

TEST_F(CommandLine, TargetErrorRendersProgressivelyAndWritesAVarianceImage) {
  write("s.pov", kValidScene);
  const auto r = vermeer({"render", "s.pov", "-o", "x.png", "--width", "16", "--height", "12", "--target-error",
                          "0.01", "--variance", "v.exr", "--stats", "stats.json", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir_ / "v.exr"));
  const auto stats = nlohmann::json::parse(read(dir_ / "stats.json"));
  EXPECT_LE(stats["estimated_error"]["rmse"].get<double>(), 0.01);
  EXPECT_GE(stats["rays"]["camera"].get<int>(), 4 * 16 * 12) << "at least the first round of 2 x 2 strata";
}

TEST_F(CommandLine, CheckValidatesWithoutRendering) {
  write("s.pov", kValidScene);
  const auto r = vermeer({"check", "s.pov"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("s.pov: valid (1 objects, 1 lights)"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir_ / "s.png"));
}

TEST_F(CommandLine, SceneErrorWritesNoOutputAndLeavesAnExistingFileAlone) {
  write("bad.pov", "sphere { 0, 1 pigment { color Red }\n");  // Red undeclared, brace unclosed
  write("keep.png", "not really a png, but it must survive");
  const auto r = vermeer({"+Ibad.pov", "+Okeep.png", "+W8", "+H8"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err.substr(0, r.err.find('\n')),
            "bad.pov:2:1: error: expected '}' to close 'sphere' opened at 1:1, found end of file");
  EXPECT_EQ(read(dir_ / "keep.png"), "not really a png, but it must survive");
  for (const auto& entry : fs::directory_iterator(dir_))
    EXPECT_TRUE(entry.path().filename() == "bad.pov" || entry.path().filename() == "keep.png")
        << "stray file " << entry.path();
}

TEST_F(CommandLine, MissingSceneFileIsASceneError) {
  const auto r = vermeer({"+Inothere.pov", "+W8", "+H8"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("nothere.pov"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "nothere.png"));
}

TEST_F(CommandLine, UnwritableOutputFailsCleanly) {
  write("s.pov", kValidScene);
  const auto r = vermeer({"+Is.pov", "+Ono/such/folder/out.png", "+W8", "+H8"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("error"), std::string::npos) << r.err;
}

TEST_F(CommandLine, UnsupportedSwitchIsWarnedAbout) {
  write("s.pov", kValidScene);
  const auto r = vermeer({"+Is.pov", "+W8", "+H8", "+Q9"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("warning: render quality (+Q9) is not supported yet"), std::string::npos) << r.err;
}

TEST_F(CommandLine, DeclareReachesTheScene) {
  // The sphere's radius comes from the command line: at 0.01 it misses
  // the centre pixel's neighbours, at 1 it fills the middle.
  write("s.pov", R"(camera { location <0, 0, -3> look_at 0 }
light_source { <2, 3, -4> color rgb 1 }
sphere { 0, R pigment { color rgb <1, 0, 0> } }
)");
  auto r = vermeer({"+Is.pov", "+Osmall.png", "+W20", "+H20", "Declare=R=0.01"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = vermeer({"+Is.pov", "+Obig.png", "+W20", "+H20", "Declare=R=1"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto small = vermeer::compare::read_rgb_image(dir_ / "small.png");
  const auto big = vermeer::compare::read_rgb_image(dir_ / "big.png");
  EXPECT_EQ(small.at(12, 12, 0), 0.0f);
  EXPECT_GT(big.at(12, 12, 0), 0.3f);
}

TEST_F(CommandLine, PluginsCommandListsTheBuiltIns) {
  const auto r = vermeer({"plugins"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* keyword : {"sphere", "plane", "box", "perspective", "point"})
    EXPECT_NE(r.out.find(keyword), std::string::npos) << keyword << " missing from:\n" << r.out;
}

TEST_F(CommandLine, SameImageForAnyThreadCount) {
  write("s.pov", kValidScene);
  ASSERT_EQ(vermeer({"render", "s.pov", "-o", "one.png", "--threads", "1", "--width", "64", "--height", "48", "+A0.1"}).exit_code, 0);
  ASSERT_EQ(vermeer({"render", "s.pov", "-o", "two.png", "--threads", "2", "--width", "64", "--height", "48", "+A0.1"}).exit_code, 0);
  EXPECT_EQ(read(dir_ / "one.png"), read(dir_ / "two.png"));
}

TEST_F(CommandLine, PluginReferenceInDocsIsCurrent) {
  // docs/plugins/README.md is generated from the built-in plugins'
  // declarations; this fails when a plugin changes and the docs do not.
  unsetenv("VERMEER_PLUGIN_PATH");
  const auto r = vermeer({"plugins", "--markdown"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const fs::path docs = fs::path(VERMEER_SOURCE_DIR) / "docs" / "plugins" / "README.md";
  EXPECT_EQ(read(docs), r.out) << "docs/plugins/README.md is out of date; regenerate it with\n"
                                  "  build/vermeer plugins --markdown > docs/plugins/README.md";
}

TEST_F(CommandLine, CompareWritesAReportAndHonoursBounds) {
  write("s.pov", kValidScene);
  // Jitter on (POV-Ray's default): the two renderers' samples differ, so
  // the images are close but not identical.
  auto r = vermeer({"compare", "s.pov", "+W32", "+H24", "+A0.3", "-o", "report", "--min-psnr", "25", "--min-ssim", "0.8"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"povray.png", "vermeer.png", "difference.png", "flip.png", "index.html", "report.json"})
    EXPECT_TRUE(fs::exists(dir_ / "report" / f)) << f;
  const auto report = nlohmann::json::parse(read(dir_ / "report" / "report.json"));
  EXPECT_TRUE(report["compared"].get<bool>());
  EXPECT_EQ(report["width"], 32);
  EXPECT_TRUE(report["povray"]["ok"].get<bool>());
  EXPECT_TRUE(report["vermeer"]["ok"].get<bool>());
  EXPECT_GT(report["povray"]["peak_memory_kib"].get<long>(), 0);
  EXPECT_GE(report["psnr"].get<double>(), 25.0);
  // Jittered edges differ a little; a viewer sees almost nothing.
  EXPECT_GT(report["flip"].get<double>(), 0.0);
  EXPECT_LT(report["flip"].get<double>(), 0.1);
  EXPECT_TRUE(report["within_bounds"].get<bool>());
  EXPECT_NE(read(dir_ / "report" / "index.html").find("<img src=\"difference.png\""), std::string::npos);

  // A bound no two different renders meet: exit 1, and the report says so.
  r = vermeer({"compare", "s.pov", "+W32", "+H24", "+A0.3", "-o", "strict", "--min-psnr", "500"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_FALSE(nlohmann::json::parse(read(dir_ / "strict" / "report.json"))["within_bounds"].get<bool>());

  // The FLIP bound counts too.
  r = vermeer({"compare", "s.pov", "+W32", "+H24", "+A0.3", "-o", "flip", "--max-flip", "1e-9"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
}

TEST_F(CommandLine, CompareReusesPovraysRenderWhileNothingChanged) {
  write("s.pov", kValidScene);
  // A POV-Ray that counts its runs (outside the scene's folder: a file
  // that changes beside the scene is rightly a reason to render again).
  fs::create_directories(dir_ / "tools");
  const fs::path counter = dir_ / "tools" / "runs";
  const fs::path fake = write("tools/counting-povray", "#!/bin/sh\necho run >> '" + counter.string() + "'\nexec povray \"$@\"\n");
  fs::permissions(fake, fs::perms::owner_all);
  auto runs = [&] {
    std::ifstream in(counter);
    return static_cast<int>(std::count(std::istreambuf_iterator<char>(in), {}, '\n'));
  };
  auto compare = [&](std::vector<std::string> extra = {}) {
    std::vector<std::string> args = {"compare", "s.pov", "+W16", "+H12", "--povray", fake.string(), "-o", "report"};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = vermeer(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return nlohmann::json::parse(read(dir_ / "report" / "report.json"));
  };
  EXPECT_FALSE(compare()["povray"]["cached"].get<bool>());
  EXPECT_EQ(runs(), 1);
  const auto again = compare();
  EXPECT_TRUE(again["povray"]["cached"].get<bool>());
  EXPECT_TRUE(again["compared"].get<bool>());
  EXPECT_EQ(runs(), 1);
  EXPECT_GT(again["povray"]["seconds"].get<double>(), 0.0);  // the first run's time

  compare({"+A0.3"});  // other switches
  EXPECT_EQ(runs(), 2);
  write("s.pov", std::string(kValidScene) + "// edited\n");  // the scene changed
  compare();
  EXPECT_EQ(runs(), 3);
  write("extra.inc", "#declare A = 1;\n");  // a file beside it changed
  compare();
  EXPECT_EQ(runs(), 4);
  compare({"--no-cache"});
  EXPECT_EQ(runs(), 5);
  EXPECT_TRUE(fs::exists(dir_ / "cache" / "vermeer" / "povray"));
}

TEST_F(CommandLine, CompareReportsAFailingPovray) {
  write("s.pov", kValidScene);
  const auto r = vermeer({"compare", "s.pov", "+W8", "+H8", "--povray", "false", "-o", "report"});
  EXPECT_EQ(r.exit_code, 1);
  const auto report = nlohmann::json::parse(read(dir_ / "report" / "report.json"));
  EXPECT_FALSE(report["povray"]["ok"].get<bool>());
  EXPECT_TRUE(report["vermeer"]["ok"].get<bool>());
  EXPECT_FALSE(report["compared"].get<bool>());
  EXPECT_NE(read(dir_ / "report" / "index.html").find("POV-Ray failed"), std::string::npos);
}

TEST_F(CommandLine, PlanSaysWhichEffectsAndWhere) {
  write("s.pov", R"(camera { location <0, 0, -3> look_at 0 }
light_source { <2, 3, -4> color rgb 1 }
sphere { 0, 1 pigment { color rgb <1, 0, 0> }
  finish { reflection 0.5 } }
)");
  const auto r = vermeer({"plan", "s.pov"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("shadows        on   1 light(s) cast shadows\n                      s.pov:2:1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("reflection     on   1 finish(es) reflect\n                      s.pov:4:3"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("refraction     off"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir_ / "s.png"));
}

TEST_F(CommandLine, StatisticsEstimateTheirOwnError) {
  write("s.pov", kValidScene);
  ASSERT_EQ(vermeer({"render", "s.pov", "--width", "32", "--height", "24", "+A0.01", "--stats", "a.json", "-o", "a.png"}).exit_code, 0);
  ASSERT_EQ(vermeer({"render", "s.pov", "--width", "32", "--height", "24", "--stats", "b.json", "-o", "b.png"}).exit_code, 0);
  const auto aa = nlohmann::json::parse(read(dir_ / "a.json"))["estimated_error"];
  const auto one = nlohmann::json::parse(read(dir_ / "b.json"))["estimated_error"];
  // Supersampled edge pixels carry a variance; one sample per pixel carries none.
  EXPECT_GT(aa["pixels_estimated"].get<int>(), 0);
  EXPECT_GT(aa["rmse"].get<double>(), 0.0);
  EXPECT_EQ(one["pixels_estimated"].get<int>(), 0);
  EXPECT_EQ(one["pixels"].get<int>(), 32 * 24);
}

TEST_F(CommandLine, CompareCorpusIndexesEveryScene) {
  fs::create_directories(dir_ / "corpus" / "sub");
  write("corpus/good.pov", kValidScene);
  write("corpus/sub/broken.pov", "sphere { 0, 1\n");  // both renderers reject it
  write("corpus/sub/also_good.pov", kValidScene);
  // Two scenes at once; the rows still come in name order.
  const auto r = vermeer({"compare", "--corpus", "corpus", "+W16", "+H12", "-o", "out", "--jobs", "2"});
  EXPECT_EQ(r.exit_code, 0) << r.err;  // nothing that rendered differed
  const auto all = nlohmann::json::parse(read(dir_ / "out" / "corpus.json"));
  ASSERT_EQ(all.size(), 3u);
  EXPECT_EQ(all[0]["scene"], "good.pov");
  EXPECT_EQ(all[0]["status"], "matches");
  EXPECT_EQ(all[0]["jobs"], 2);
  EXPECT_EQ(all[1]["scene"], "sub/also_good.pov");
  EXPECT_EQ(all[1]["status"], "matches");
  EXPECT_EQ(all[2]["scene"], "sub/broken.pov");
  EXPECT_EQ(all[2]["status"], "POV-Ray failed");
  const std::string index = read(dir_ / "out" / "index.html");
  EXPECT_NE(index.find("<a href=\"good/index.html\">good.pov</a>"), std::string::npos);
  EXPECT_NE(index.find("<a href=\"sub/broken/index.html\">sub/broken.pov</a>"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir_ / "out" / "good" / "difference.png"));
  const std::string summary = read(dir_ / "out" / "summary.md");
  EXPECT_NE(summary.find("| sub | 2 | 1 | 0 | 0 | 1 | 0 |"), std::string::npos) << summary;
  EXPECT_NE(summary.find("| **all** | 3 | 2 | 0 | 0 | 1 | 0 |"), std::string::npos) << summary;
}

TEST_F(CommandLine, CompareCorpusHoldsScenesToTheirExpectedStatus) {
  fs::create_directories(dir_ / "corpus" / "sub");
  write("corpus/good.pov", kValidScene);
  write("corpus/unlisted.pov", kValidScene);
  write("corpus/sub/broken.pov", "sphere { 0, 1\n");
  write("expect.txt", "# scene  status\ngood.pov matches\nsub/broken.pov   POV-Ray failed  # both reject it\n");
  auto r = vermeer({"compare", "--corpus", "corpus", "--expect", "expect.txt", "+W16", "+H12", "-o", "out"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const auto all = nlohmann::json::parse(read(dir_ / "out" / "corpus.json"));
  ASSERT_EQ(all.size(), 2u);  // only the listed scenes
  EXPECT_EQ(all[0]["scene"], "good.pov");

  // A scene listed as matching that does not match fails the run.
  write("expect.txt", "good.pov matches\nsub/broken.pov matches\n");
  r = vermeer({"compare", "--corpus", "corpus", "--expect", "expect.txt", "+W16", "+H12", "-o", "out"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("REGRESSED: sub/broken.pov: expected 'matches', now 'POV-Ray failed'"), std::string::npos) << r.err;

  // One that does better than expected is news, not a failure.
  write("expect.txt", "good.pov differs\n");
  r = vermeer({"compare", "--corpus", "corpus", "--expect", "expect.txt", "+W16", "+H12", "-o", "out"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("changed: good.pov: expected 'differs', now 'matches' (update the expectations)"), std::string::npos) << r.err;

  write("expect.txt", "missing.pov matches\n");
  EXPECT_EQ(vermeer({"compare", "--corpus", "corpus", "--expect", "expect.txt", "-o", "out"}).exit_code, 2);
  write("expect.txt", "good.pov splendid\n");
  r = vermeer({"compare", "--corpus", "corpus", "--expect", "expect.txt", "-o", "out"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("expect.txt:1: expected a scene and a status"), std::string::npos) << r.err;
}

TEST_F(CommandLine, LimitOptionsTakeAnyPositiveNumber) {
  // Each limit checks only that it is positive (a merge once gave them
  // --spp's square-number check).
  write("s.pov", kValidScene);
  const auto r = vermeer({"render", "s.pov", "+W8", "+H6", "--max-include-depth", "5", "--max-macro-depth", "7",
                          "--max-loop-iterations", "3", "--max-nesting", "50", "--max-parse-seconds", "2.5",
                          "--max-image-pixels", "48", "-o", "out.png"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir_ / "out.png"));
  EXPECT_EQ(vermeer({"render", "s.pov", "--max-nesting", "0"}).exit_code, 2);
  EXPECT_EQ(vermeer({"render", "s.pov", "+W8", "+H6", "--max-image-pixels", "47"}).exit_code, 2);
}

TEST_F(CommandLine, AChainOfStraightThroughSurfacesEnds) {
  // 600 transparent planes without an ior: each ray continues at the same
  // trace level (POV-Ray's rule), so only the chain bound (256) stops it;
  // without it a few thousand such surfaces (objects/mesh2.pov of
  // povray-examples) overflowed the render thread's stack.
  write("s.pov", R"(camera { location <0, 0, -1> look_at 0 }
#for (I, 0, 599) plane { z, I * 0.001 pigment { rgbt <1, 1, 1, 0.999> } finish { ambient 1 } } #end
)");
  const auto r = vermeer({"render", "s.pov", "+W4", "+H3", "--stats", "s.json", "-o", "s.png"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto stats = nlohmann::json::parse(read(dir_ / "s.json"));
  EXPECT_GT(stats["rays"]["depth_limited"].get<long>(), 0) << stats.dump(2);
}

// PNG output is written with libpng: a render to PNG never loads
// OpenImageIO's 260 libraries (docs/performance.md, "The image module's
// cost"), while a format only OpenImageIO writes does. The dynamic linker's
// own trace (LD_DEBUG=files) names every library the process opens.
TEST_F(CommandLine, APngRenderDoesNotLoadOpenImageIoButAnExrRenderDoes) {
  const fs::path scene = write("scene.pov", kValidScene);
  setenv("LD_DEBUG", "files", 1);
  const ProcessResult png = vermeer({"render", scene.string(), "-o", (dir_ / "out.png").string(), "--width", "8", "--height", "6"});
  const ProcessResult exr = vermeer({"render", scene.string(), "-o", (dir_ / "out.exr").string(), "--width", "8", "--height", "6"});
  unsetenv("LD_DEBUG");
  ASSERT_EQ(png.exit_code, 0) << png.err;
  ASSERT_EQ(exr.exit_code, 0) << exr.err;
  EXPECT_TRUE(fs::exists(dir_ / "out.png"));
  EXPECT_TRUE(fs::exists(dir_ / "out.exr"));
  EXPECT_EQ(png.err.find("libOpenImageIO"), std::string::npos);
  EXPECT_NE(exr.err.find("libOpenImageIO"), std::string::npos);
}
