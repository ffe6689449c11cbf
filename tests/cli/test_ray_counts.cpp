// Ray counts of whole scenes read from text: what a scene declares but
// never uses costs nothing (the effect plan looks at what is in the scene,
// not at what its text names).

#include "process.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <fstream>

namespace fs = std::filesystem;

namespace {

class RayCountsOfScenes : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("vermeer-rays-" + std::string(info->name()) + "-" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// The --stats JSON of rendering `text`, and the output of `vermeer plan`.
  std::pair<nlohmann::json, std::string> render(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / (name + ".pov")) << text;
    const auto r = vermeer::cli::run_process({VERMEER_EXECUTABLE, "render", name + ".pov", "+W40", "+H30", "+A0.1",
                                              "-o", name + ".png", "--stats", name + ".json", "-q", "--threads", "2"},
                                             dir_, std::chrono::seconds(60));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    const auto plan = vermeer::cli::run_process({VERMEER_EXECUTABLE, "plan", name + ".pov"}, dir_, std::chrono::seconds(60));
    std::ifstream in(dir_ / (name + ".json"));
    return {nlohmann::json::parse(in), plan.out};
  }
  fs::path dir_;
};

const char* kScene = R"(#version 3.7;
global_settings { assumed_gamma 1 }
#include "colors.inc"
camera { location <0, 1, -4> look_at <0, 0.5, 0> }
light_source { <3, 5, -4> color White }
plane { y, 0 pigment { checker White, Gray50 } finish { reflection 0.2 } }
sphere { <0, 1, 0>, 1 pigment { Red } finish { phong 0.6 } }
)";

// Glass as POV-Ray's include files make it, declared and put in an object
// that is itself only declared: none of it is in the scene.
const char* kUnusedGlass = R"(
#include "glass.inc"
#declare Glass = material { texture { pigment { color rgbf <0.98, 0.98, 0.98, 0.9> } finish { F_Glass4 } }
                            interior { I_Glass caustics 1 } }
#declare GlassBall = sphere { <1.5, 0.5, 0>, 0.5 material { Glass } }
#declare Clear = texture { pigment { rgbt 1 } }
)";

TEST_F(RayCountsOfScenes, AGlassMaterialDeclaredButUnusedCostsNoRay) {
  const auto [plain, plain_plan] = render("plain", kScene);
  const auto [declared, declared_plan] = render("declared", std::string(kScene) + kUnusedGlass);
  EXPECT_EQ(plain["rays"], declared["rays"]) << plain["rays"].dump() << "\n" << declared["rays"].dump();
  EXPECT_EQ(plain["samples"], declared["samples"]);
  EXPECT_EQ(plain["rays"]["refraction"], 0);
  EXPECT_GT(plain["rays"]["reflection"].get<long>(), 0) << "the scene does reflect, so the counts are compared for real";
  // The plans are the same but for the file name.
  std::string renamed = declared_plan;
  for (auto at = renamed.find("declared.pov"); at != std::string::npos; at = renamed.find("declared.pov", at))
    renamed.replace(at, 12, "plain.pov");
  EXPECT_EQ(plain_plan, renamed);
  // The same glass put in the scene does refract.
  const auto [used, used_plan] = render("used", std::string(kScene) + kUnusedGlass + "object { GlassBall }\n");
  EXPECT_GT(used["rays"]["refraction"].get<long>(), 0);
  EXPECT_NE(used_plan, plain_plan);
}

}  // namespace
