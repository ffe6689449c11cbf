// Malformed and hostile scenes through the `vermeer` command: the exact
// message and position, the source line with a caret, the exit code, a
// time limit, and no file written. The corpus is tests/bad/ (see its
// README); cases too large to keep as files are generated here.

#include "process.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <sstream>

namespace fs = std::filesystem;

namespace {

struct BadScene {
  std::string name;
  std::function<std::string()> text;  ///< the scene's bytes
  int exit_code = 1;
  std::string first_line;  ///< the whole first line of stderr
  std::string caret_line;  ///< the line after the source line ("" when not checked)
  std::vector<std::string> args;
};

void PrintTo(const BadScene& s, std::ostream* os) { *os << s.name; }

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

const fs::path kCorpus = fs::path(VERMEER_SOURCE_DIR) / "tests" / "bad";

/// Every <name>.pov of tests/bad with its <name>.expect.
std::vector<BadScene> corpus() {
  std::vector<BadScene> cases;
  for (const auto& entry : fs::directory_iterator(kCorpus)) {
    if (entry.path().extension() != ".pov") continue;
    BadScene c;
    c.name = entry.path().stem().string();
    const fs::path scene = entry.path();
    c.text = [scene] { return read(scene); };
    std::istringstream expect(read(fs::path(scene).replace_extension(".expect")));
    for (std::string line; std::getline(expect, line);) {
      const auto colon = line.find(": ");
      if (colon == std::string::npos) continue;
      const std::string key = line.substr(0, colon), value = line.substr(colon + 2);
      if (key == "exit") c.exit_code = std::stoi(value);
      else if (key == "error") c.first_line = value;
      else if (key == "caret") c.caret_line = value;
      else if (key == "args") {
        std::istringstream words(value);
        for (std::string w; words >> w;) c.args.push_back(w);
      }
    }
    cases.push_back(std::move(c));
  }
  std::sort(cases.begin(), cases.end(), [](const BadScene& a, const BadScene& b) { return a.name < b.name; });
  return cases;
}

std::vector<BadScene> generated() {
  std::vector<BadScene> cases;
  cases.push_back({"nested_braces_100000", [] {
                     std::string text;
                     for (int i = 0; i < 100000; ++i) text += "union { ";
                     return text;
                   }, 1,
                   "nested_braces_100000.pov:1:8001: error: nesting deeper than 1000 levels (braces, parentheses, "
                   "operators or directives)",
                   "", {}});
  cases.push_back({"line_of_10_megabytes", [] { return "#declare S = \"" + std::string(10 << 20, 'x') + "\"\n#declare T = ;\n"; },
                   1, "line_of_10_megabytes.pov:2:14: error: expected a value, found ';'", "", {}});
  cases.push_back({"image_too_large", [] { return std::string("sphere { 0, 1 }\n"); }, 2,
                   "vermeer: error: an image of 100000 x 100000 pixels is larger than the limit of 67108864 pixels "
                   "(raise it with --max-image-pixels)",
                   "", {"+W100000", "+H100000"}});
  return cases;
}

std::vector<BadScene> all_cases() {
  auto cases = corpus();
  for (auto& c : generated()) cases.push_back(std::move(c));
  return cases;
}

class SceneErrors : public ::testing::TestWithParam<BadScene> {};

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

TEST(SceneErrorCorpus, EveryCaseHasItsExpectations) {
  const auto cases = corpus();
  EXPECT_GE(cases.size(), 25u);
  for (const auto& c : cases) {
    EXPECT_FALSE(c.first_line.empty()) << c.name << ".expect gives no error line";
    EXPECT_TRUE(fs::exists(kCorpus / (c.name + ".expect"))) << c.name;
  }
}

TEST_P(SceneErrors, ReportedAtTheirPositionWithNoOutput) {
  const BadScene& scene = GetParam();
  // A folder of its own inside a folder of its own, so that a file written
  // beside the scene's folder ("../x") would be seen.
  const fs::path outer = fs::temp_directory_path() / ("vermeer-bad-" + scene.name + "-" + std::to_string(getpid()));
  const fs::path dir = outer / "scene";
  fs::remove_all(outer);
  fs::create_directories(dir);
  const std::string file = scene.name + ".pov";
  std::ofstream(dir / file, std::ios::binary) << scene.text();

  std::vector<std::string> argv = {VERMEER_EXECUTABLE, "render", file, "+W8", "+H8"};
  argv.insert(argv.end(), scene.args.begin(), scene.args.end());
  // Each answer within a minute (several under the sanitizers, which run
  // the 10 million iterations of endless_while several times slower).
  const auto r = vermeer::cli::run_process(argv, dir, std::chrono::seconds(60 * VERMEER_TEST_TIME_SCALE));
  EXPECT_FALSE(r.timed_out) << "no answer in time";
  EXPECT_EQ(r.exit_code, scene.exit_code) << r.err.substr(0, 2000);
  const auto err = lines(r.err);
  ASSERT_FALSE(err.empty());
  EXPECT_EQ(err[0], scene.first_line);
  if (!scene.caret_line.empty()) {
    ASSERT_GE(err.size(), 3u) << r.err;
    EXPECT_EQ(err[2], scene.caret_line) << r.err;
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1) << "a file was written";
  EXPECT_EQ(std::distance(fs::directory_iterator(outer), fs::directory_iterator()), 1)
      << "a file was written beside the scene's folder";
  fs::remove_all(outer);
}

INSTANTIATE_TEST_SUITE_P(Bad, SceneErrors, ::testing::ValuesIn(all_cases()),
                         [](const ::testing::TestParamInfo<BadScene>& info) { return info.param.name; });

}  // namespace
