// Reference tests: every scene in tests/scenes/ is rendered by POV-Ray 3.7
// (Debian's povray) and by vermeer at the same size and settings, and the
// two images must agree within the bounds the scene's header states:
//
//   // reference: psnr 32 ssim 0.97 [size 320x240] [args +A0.3]
//
// The bounds only ever tighten. On failure both images and an amplified
// difference image are kept under <build>/test-artifacts/reference/<scene>/.
// POV-Ray's images are rendered here, at test time: none is committed.

#include "compare/image_metrics.hpp"
#include "process.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

#include <fstream>
#include <regex>
#include <sstream>

namespace fs = std::filesystem;
using namespace vermeer;

namespace {

struct ReferenceScene {
  std::string name;
  fs::path path;
  double min_psnr = 0;
  double min_ssim = 0;
  int width = 320, height = 240;
  std::vector<std::string> args;
};

ReferenceScene read_header(const fs::path& path) {
  ReferenceScene scene;
  scene.name = path.stem().string();
  scene.path = path;
  std::ifstream in(path);
  std::string line;
  const std::regex header(R"(//\s*reference:\s*(.*))");
  while (std::getline(in, line)) {
    std::smatch m;
    if (!std::regex_search(line, m, header)) continue;
    std::istringstream words(m[1].str());
    std::string key;
    while (words >> key) {
      if (key == "psnr") words >> scene.min_psnr;
      else if (key == "ssim") words >> scene.min_ssim;
      else if (key == "size") {
        std::string size;
        words >> size;
        const auto x = size.find('x');
        scene.width = std::stoi(size.substr(0, x));
        scene.height = std::stoi(size.substr(x + 1));
      } else if (key == "args") {
        std::string a;
        while (words >> a) scene.args.push_back(a);
      }
    }
    break;
  }
  return scene;
}

std::vector<ReferenceScene> all_scenes() {
  std::vector<ReferenceScene> scenes;
  const fs::path folder = fs::path(VERMEER_SOURCE_DIR) / "tests" / "scenes";
  for (const auto& entry : fs::directory_iterator(folder))
    if (entry.path().extension() == ".pov") scenes.push_back(read_header(entry.path()));
  std::sort(scenes.begin(), scenes.end(), [](auto& a, auto& b) { return a.name < b.name; });
  return scenes;
}

std::string tail(const std::string& text, size_t n = 2000) {
  return text.size() > n ? text.substr(text.size() - n) : text;
}

void PrintTo(const ReferenceScene& scene, std::ostream* os) { *os << scene.name; }

class Reference : public ::testing::TestWithParam<ReferenceScene> {};

TEST_P(Reference, MatchesPovray) {
  const ReferenceScene& scene = GetParam();
  ASSERT_GT(scene.min_psnr, 0) << scene.path << " has no '// reference: psnr N ssim S' header";
  ASSERT_GT(scene.min_ssim, 0) << scene.path << " has no '// reference: psnr N ssim S' header";

  // POV-Ray's I/O restrictions (Debian's povray.conf) allow the current
  // folder and /tmp, so both renderers work on a copy in a fresh folder.
  const fs::path work = fs::temp_directory_path() / ("vermeer-reference-" + scene.name + "-" + std::to_string(getpid()));
  fs::remove_all(work);
  fs::create_directories(work);
  fs::copy_file(scene.path, work / scene.path.filename());
  // Image files the scenes read (image_map) are made there by
  // make_images.sh (oiiotool); none is committed.
  if (const fs::path maker = scene.path.parent_path() / "make_images.sh"; fs::exists(maker)) {
    const std::string command = "bash '" + maker.string() + "' '" + work.string() + "' 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
  }

  std::vector<std::string> common = {"+I" + scene.path.filename().string(), "+W" + std::to_string(scene.width),
                                     "+H" + std::to_string(scene.height), "-D", "+FN"};
  common.insert(common.end(), scene.args.begin(), scene.args.end());

  std::vector<std::string> povray = {"povray"};
  povray.insert(povray.end(), common.begin(), common.end());
  povray.push_back("+Opovray.png");
  const auto pov = cli::run_process(povray, work);
  ASSERT_EQ(pov.exit_code, 0) << "POV-Ray failed on " << scene.name << ":\n" << tail(pov.err);

  std::vector<std::string> ours = {VERMEER_EXECUTABLE};
  ours.insert(ours.end(), common.begin(), common.end());
  ours.push_back("+Overmeer.png");
  const auto mine = cli::run_process(ours, work);
  ASSERT_EQ(mine.exit_code, 0) << "vermeer failed on " << scene.name << ":\n" << tail(mine.err);

  const auto a = compare::read_rgb_image(work / "povray.png");
  const auto b = compare::read_rgb_image(work / "vermeer.png");
  ASSERT_EQ(a.width, b.width);
  ASSERT_EQ(a.height, b.height);
  const double p = compare::psnr(a, b);
  const double s = compare::ssim(a, b);
  RecordProperty("psnr", std::to_string(p));
  RecordProperty("ssim", std::to_string(s));
  std::printf("[reference] %s psnr %.2f dB ssim %.4f (bounds %.1f / %.3f)\n", scene.name.c_str(), p, s,
              scene.min_psnr, scene.min_ssim);

  const bool ok = p >= scene.min_psnr && s >= scene.min_ssim;
  if (!ok) {
    const fs::path keep = fs::path(VERMEER_ARTIFACT_DIR) / "reference" / scene.name;
    fs::create_directories(keep);
    fs::copy_file(work / "povray.png", keep / "povray.png", fs::copy_options::overwrite_existing);
    fs::copy_file(work / "vermeer.png", keep / "vermeer.png", fs::copy_options::overwrite_existing);
    compare::write_rgb_image(compare::difference_image(a, b), keep / "difference.png");
  }
  EXPECT_GE(p, scene.min_psnr) << scene.name << ": images kept in " << VERMEER_ARTIFACT_DIR;
  EXPECT_GE(s, scene.min_ssim) << scene.name << ": images kept in " << VERMEER_ARTIFACT_DIR;
  fs::remove_all(work);
}

INSTANTIATE_TEST_SUITE_P(Scenes, Reference, ::testing::ValuesIn(all_scenes()),
                         [](const ::testing::TestParamInfo<ReferenceScene>& info) {
                           std::string name = info.param.name;
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

}  // namespace
