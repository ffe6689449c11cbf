// Malformed scenes through the `vermeer` command: the exact message and
// position, the source line with a caret, exit code 1, and no output file.

#include "process.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace fs = std::filesystem;

namespace {

struct BadScene {
  const char* name;
  const char* text;
  const char* first_line;  ///< the whole first line of stderr
  const char* caret_line;  ///< the line after the source line ("" when none is shown)
};

void PrintTo(const BadScene& s, std::ostream* os) { *os << s.name; }

const BadScene kBadScenes[] = {
    {"unclosed_brace", "sphere { 0, 1 pigment { color rgb 1 }\n",
     "unclosed_brace.pov:2:1: error: expected '}' to close 'sphere' opened at 1:1, found end of file", ""},
    {"missing_value", "sphere { 0, 1\n  finish { phong }\n}\n",
     "missing_value.pov:2:18: error: expected a float after 'phong', found '}'", "                     ^"},
    {"undeclared_identifier", "sphere { 0, 1 pigment { color Redd } }\n",
     "undeclared_identifier.pov:1:31: error: undeclared identifier 'Redd'", "                                  ^"},
    {"missing_include", "#include \"nothere.inc\"\n",
     "missing_include.pov:1:10: error: cannot open include file 'nothere.inc'", "             ^"},
    {"wrong_type", "sphere { 0, \"big\" }\n",
     "wrong_type.pov:1:13: error: expected a float for 'radius' of 'sphere', found a string", "                ^"},
    {"too_many_values", "sphere { 0, 1, 2 }\n",
     "too_many_values.pov:1:16: error: too many values in 'sphere': it takes 2 (center, radius)",
     "                   ^"},
    {"missing_parameter", "sphere { <0,0,0> }\n",
     "missing_parameter.pov:1:1: error: sphere: missing required parameter 'radius'", "    ^"},
    {"missing_parenthesis", "#declare A = (1 + 2;\nsphere { 0, A }\n",
     "missing_parenthesis.pov:1:20: error: expected ')', found ';'", "                       ^"},
    {"division_by_zero", "#declare A = 1/0;\n", "division_by_zero.pov:1:16: error: division by zero",
     "                   ^"},
    {"unterminated_string", "#declare S = \"abc;\n",
     "unterminated_string.pov:1:19: error: unterminated string, found byte 0x0a", "                      ^"},
    {"binary_garbage", "\x01\x02\xff\xfe sphere", "binary_garbage.pov:1:1: error: unexpected byte 0x01", "    ^"},
};

class SceneErrors : public ::testing::TestWithParam<BadScene> {};

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  size_t start = 0;
  while (start < text.size()) {
    const size_t end = text.find('\n', start);
    out.push_back(text.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return out;
}

TEST_P(SceneErrors, ReportedAtTheirPositionWithNoOutput) {
  const BadScene& scene = GetParam();
  const fs::path dir = fs::temp_directory_path() / ("vermeer-bad-" + std::string(scene.name) + "-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string file = std::string(scene.name) + ".pov";
  std::ofstream(dir / file, std::ios::binary) << scene.text;

  const auto r = vermeer::cli::run_process({VERMEER_EXECUTABLE, "+I" + file, "+W8", "+H8", "-D"}, dir,
                                                    std::chrono::seconds(30));
  EXPECT_FALSE(r.timed_out);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const auto err = lines(r.err);
  ASSERT_FALSE(err.empty());
  EXPECT_EQ(err[0], scene.first_line);
  if (*scene.caret_line) {
    ASSERT_GE(err.size(), 3u) << r.err;
    EXPECT_EQ(err[2], scene.caret_line) << r.err;
  }
  EXPECT_FALSE(fs::exists(dir / (std::string(scene.name) + ".png")));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1) << "a file was written";
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Bad, SceneErrors, ::testing::ValuesIn(kBadScenes),
                         [](const ::testing::TestParamInfo<BadScene>& info) { return std::string(info.param.name); });

}  // namespace
