// The compare reports as a person sees them: `vermeer compare --corpus` on a
// few scenes, then the pages opened in headless Chromium (Debian's
// `chromium`, which `quickstart.sh test` installs). The pages must load
// without console messages, every image must load, the scene table must
// sort and filter, and the slider must move. Screenshots are kept under
// <build>/test-artifacts/compare/.

#include "process.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>
#include <regex>
#include <sstream>

namespace fs = std::filesystem;
using vermeer::cli::ProcessResult;
using vermeer::cli::run_process;

namespace {

const char* kScene = R"(#include "colors.inc"
camera { location <0, 0, -3> look_at 0 }
light_source { <2, 3, -4> color White }
sphere { 0, 1 pigment { color %s } finish { phong 0.5 } }
)";

std::string scene_with(const char* colour) {
  char b[512];
  std::snprintf(b, sizeof b, kScene, colour);
  return b;
}

// Runs in the page that holds the report in a frame; it writes what it
// found as JSON into #result, which --dump-dom prints.
const char* kIndexProbe = R"(
const frame = document.getElementById('f');
frame.addEventListener('load', () => {
  const d = frame.contentDocument;
  const images = Array.from(d.images).map((i) => ({ src: i.getAttribute('src'), ok: i.complete && i.naturalWidth > 0 }));
  const body = d.getElementById('scenes').tBodies[0];
  const header = Array.from(d.querySelectorAll('#scenes th')).find((th) => th.textContent === 'PSNR');
  const column = header.cellIndex;
  const psnrs = () => Array.from(body.rows).map((r) => r.cells[column].textContent);
  header.click();
  const ascending = psnrs();
  header.click();
  const descending = psnrs();
  const filter = d.getElementById('filter');
  filter.value = 'POV-Ray failed';
  filter.dispatchEvent(new Event('change'));
  const shown = Array.from(body.rows).filter((r) => !r.hidden).map((r) => r.dataset.status);
  document.getElementById('result').textContent = JSON.stringify({ images, ascending, descending, shown });
});
)";

const char* kScenePageProbe = R"(
const frame = document.getElementById('f');
frame.addEventListener('load', () => {
  const d = frame.contentDocument;
  const images = Array.from(d.images).map((i) => ({ src: i.getAttribute('src'), ok: i.complete && i.naturalWidth > 0 }));
  const split = d.getElementById('split');
  split.value = 20;
  split.dispatchEvent(new Event('input'));
  const overlay = d.getElementById('top').style.width;
  document.getElementById('result').textContent = JSON.stringify({ images, overlay });
});
)";

class ReportInBrowser : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("vermeer-browser-" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "corpus" / "sub");
    setenv("XDG_CACHE_HOME", (dir_ / "cache").c_str(), 1);
    artifacts_ = fs::path(VERMEER_ARTIFACT_DIR) / "compare";
    fs::create_directories(artifacts_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  void write(const std::string& name, const std::string& text) { std::ofstream(dir_ / name) << text; }

  std::vector<std::string> chromium(std::vector<std::string> args) const {
    std::vector<std::string> argv = {"chromium", "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
                                     "--no-first-run", "--disable-background-networking", "--disable-component-update",
                                     "--disable-sync", "--user-data-dir=" + (dir_ / "chromium-profile").string(),
                                     "--allow-file-access-from-files", "--window-size=1280,1024"};
    argv.insert(argv.end(), args.begin(), args.end());
    return argv;
  }

  /// The console messages a page logs while it loads (none are expected).
  std::vector<std::string> console_of(const fs::path& page) const {
    const ProcessResult r = run_process(chromium({"--enable-logging=stderr", "--v=0", "--dump-dom", "file://" + page.string()}),
                                        dir_, std::chrono::seconds(120));
    EXPECT_EQ(r.exit_code, 0) << "is Debian's chromium installed? " << r.err.substr(0, 2000);
    std::vector<std::string> messages;
    std::istringstream lines(r.err);
    for (std::string line; std::getline(lines, line);)
      if (line.find(":CONSOLE") != std::string::npos) messages.push_back(line);
    return messages;
  }

  /// Opens `page` in a frame of a probe page and returns what the probe found.
  nlohmann::json probe(const fs::path& page, const char* script) const {
    const fs::path probe_page = page.parent_path() / "probe.html";
    std::ofstream(probe_page) << "<!DOCTYPE html><html><body><pre id=\"result\">pending</pre><iframe id=\"f\" src=\""
                              << page.filename().string() << "\" width=\"1200\" height=\"900\"></iframe><script>" << script
                              << "</script></body></html>\n";
    const ProcessResult r = run_process(chromium({"--virtual-time-budget=10000", "--dump-dom", "file://" + probe_page.string()}),
                                        dir_, std::chrono::seconds(120));
    fs::remove(probe_page);
    std::smatch m;
    static const std::regex result("<pre id=\"result\">([^<]*)</pre>");
    if (!std::regex_search(r.out, m, result)) {
      ADD_FAILURE() << "no probe result; chromium said: " << r.err.substr(0, 2000);
      return {};
    }
    std::string text = m[1];
    for (auto [entity, c] : {std::pair{"&quot;", "\""}, std::pair{"&lt;", "<"}, std::pair{"&gt;", ">"}, std::pair{"&amp;", "&"}})
      for (size_t at; (at = text.find(entity)) != std::string::npos;) text.replace(at, std::string(entity).size(), c);
    if (text == "pending") {
      ADD_FAILURE() << "the page did not load in time";
      return {};
    }
    return nlohmann::json::parse(text);
  }

  void screenshot(const fs::path& page, const std::string& name) const {
    const fs::path shot = artifacts_ / name;
    const ProcessResult r = run_process(chromium({"--screenshot=" + shot.string(), "file://" + page.string()}), dir_,
                                        std::chrono::seconds(120));
    EXPECT_EQ(r.exit_code, 0) << r.err.substr(0, 2000);
    EXPECT_GT(fs::exists(shot) ? fs::file_size(shot) : 0, 1000u) << shot;
  }

  fs::path dir_, artifacts_;
};

}  // namespace

TEST_F(ReportInBrowser, CorpusIndexAndScenePagesWork) {
  write("corpus/red.pov", scene_with("Red"));
  write("corpus/sub/green.pov", scene_with("Green"));
  write("corpus/sub/broken.pov", "sphere { 0, 1\n");
  const ProcessResult compare =
      run_process({VERMEER_EXECUTABLE, "compare", "--corpus", "corpus", "+W48", "+H36", "+A0.3", "-o", "out", "--jobs", "2"},
                  dir_, std::chrono::seconds(300));
  ASSERT_EQ(compare.exit_code, 0) << compare.err;

  const fs::path index = dir_ / "out" / "index.html";
  EXPECT_EQ(console_of(index), std::vector<std::string>{});
  const nlohmann::json found = probe(index, kIndexProbe);
  ASSERT_FALSE(found.is_null());
  ASSERT_EQ(found["images"].size(), 6u);  // three per scene that both rendered
  for (const auto& image : found["images"]) EXPECT_TRUE(image["ok"].get<bool>()) << image["src"];
  // Sorting by PSNR: the failed scene (no figure) first, then ascending; a
  // second click reverses.
  const auto ascending = found["ascending"].get<std::vector<std::string>>();
  const auto descending = found["descending"].get<std::vector<std::string>>();
  ASSERT_EQ(ascending.size(), 3u);
  EXPECT_EQ(ascending[0], "");
  EXPECT_LE(std::stod(ascending[1] == "inf" ? "1e9" : ascending[1]), std::stod(ascending[2] == "inf" ? "1e9" : ascending[2]));
  EXPECT_EQ(descending, std::vector<std::string>(ascending.rbegin(), ascending.rend()));
  EXPECT_EQ(found["shown"], nlohmann::json::array({"POV-Ray failed"}));
  screenshot(index, "corpus-index.png");

  const fs::path page = dir_ / "out" / "red" / "index.html";
  EXPECT_EQ(console_of(page), std::vector<std::string>{});
  const nlohmann::json scene = probe(page, kScenePageProbe);
  ASSERT_FALSE(scene.is_null());
  EXPECT_GE(scene["images"].size(), 6u);  // side by side (four) and the slider's two
  for (const auto& image : scene["images"]) EXPECT_TRUE(image["ok"].get<bool>()) << image["src"];
  EXPECT_EQ(scene["overlay"], "20%");
  screenshot(page, "scene-report.png");
}
