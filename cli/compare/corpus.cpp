// `vermeer compare --corpus DIR`: the comparison over a whole folder of
// scenes, with an index page a person can sort and filter.
#include "compare/compare_command.hpp"
#include "compare/compare_report.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>

namespace fs = std::filesystem;

namespace vermeer::cli {
namespace {

/// What a scene's comparison came to, worst last.
enum class Status { Matches, Differs, Unsupported, PovrayFailed, VermeerFailed };

const char* to_string(Status s) {
  switch (s) {
    case Status::Matches: return "matches";
    case Status::Differs: return "differs";
    case Status::Unsupported: return "unsupported features";
    case Status::PovrayFailed: return "POV-Ray failed";
    case Status::VermeerFailed: return "vermeer failed";
  }
  return "?";
}

struct Row {
  std::string scene;   ///< relative to the corpus
  std::string folder;  ///< its first folder, for the totals
  std::string report;  ///< the scene's report folder, relative to the index
  Status status = Status::Matches;
  CompareReport result;
};

Status classify(const CompareReport& r) {
  if (!r.povray.ok) return Status::PovrayFailed;
  if (!r.vermeer.ok) return Status::VermeerFailed;
  if (r.compared && r.within_bounds) return Status::Matches;
  return r.not_rendered.empty() ? Status::Differs : Status::Unsupported;
}

std::string escape(const std::string& text) {
  std::string out;
  for (char c : text) out += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : c == '"' ? "&quot;" : std::string(1, c);
  return out;
}

std::string fixed(double v, int digits) {
  if (std::isinf(v)) return "inf";
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

std::string index_html(const std::vector<Row>& rows, const std::map<std::string, std::map<Status, int>>& totals) {
  std::string out = R"(<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>vermeer compare: corpus</title>
<style>
body { font-family: sans-serif; margin: 2em; } table { border-collapse: collapse; }
th, td { padding: 0.2em 0.6em; border-bottom: 1px solid #ddd; text-align: left; vertical-align: middle; }
th.sort { cursor: pointer; text-decoration: underline; } img { height: 48px; image-rendering: pixelated; }
.matches { color: #060; } .differs { color: #a00; } .failed { color: #a0a; }
</style></head><body>
<h1>vermeer against POV-Ray</h1>
<h2>Totals per folder</h2>
<table id="totals"><thead><tr><th>folder</th>)";
  for (int s = 0; s <= static_cast<int>(Status::VermeerFailed); ++s) out += "<th>" + std::string(to_string(static_cast<Status>(s))) + "</th>";
  out += "<th>scenes</th></tr></thead><tbody>\n";
  for (const auto& [folder, counts] : totals) {
    int all = 0;
    out += "<tr><td>" + escape(folder) + "</td>";
    for (int s = 0; s <= static_cast<int>(Status::VermeerFailed); ++s) {
      const auto it = counts.find(static_cast<Status>(s));
      const int n = it == counts.end() ? 0 : it->second;
      all += n;
      out += "<td>" + std::to_string(n) + "</td>";
    }
    out += "<td>" + std::to_string(all) + "</td></tr>\n";
  }
  out += R"(</tbody></table>
<h2>Scenes</h2>
<p><label>Show <select id="filter"><option value="">all</option>)";
  for (int s = 0; s <= static_cast<int>(Status::VermeerFailed); ++s)
    out += "<option>" + std::string(to_string(static_cast<Status>(s))) + "</option>";
  out += R"(</select></label></p>
<table id="scenes"><thead><tr><th class="sort" data-type="text">scene</th><th>POV-Ray</th><th>vermeer</th><th>difference</th>
<th class="sort" data-type="text">status</th><th class="sort" data-type="number">PSNR</th><th class="sort" data-type="number">SSIM</th><th class="sort" data-type="number">FLIP</th>
<th class="sort" data-type="number">POV-Ray s</th><th class="sort" data-type="number">vermeer s</th><th class="sort" data-type="number">ratio</th></tr></thead><tbody>
)";
  for (const Row& row : rows) {
    const CompareReport& r = row.result;
    const std::string cls = row.status == Status::Matches ? "matches"
                            : row.status == Status::PovrayFailed || row.status == Status::VermeerFailed ? "failed"
                                                                                                          : "differs";
    auto image = [&](const char* name, bool present) {
      return present ? "<td><img src=\"" + escape(row.report + "/" + name) + "\" alt=\"" + name + "\"></td>" : std::string("<td></td>");
    };
    const double ratio = r.povray.ok && r.vermeer.ok && r.vermeer.wall_seconds > 0 ? r.povray.wall_seconds / r.vermeer.wall_seconds : 0;
    out += "<tr data-status=\"" + std::string(to_string(row.status)) + "\"><td><a href=\"" + escape(row.report + "/index.html") +
           "\">" + escape(row.scene) + "</a></td>" + image("povray.png", r.povray.ok) + image("vermeer.png", r.vermeer.ok) +
           image("difference.png", r.compared) + "<td class=\"" + cls + "\">" + to_string(row.status) + "</td><td>" +
           (r.compared ? fixed(r.psnr, 2) : "") + "</td><td>" + (r.compared ? fixed(r.ssim, 4) : "") + "</td><td>" + (r.compared ? fixed(r.flip, 4) : "") + "</td><td>" +
           (r.povray.ok ? fixed(r.povray.wall_seconds, 3) : "") + "</td><td>" + (r.vermeer.ok ? fixed(r.vermeer.wall_seconds, 3) : "") +
           "</td><td>" + (ratio > 0 ? fixed(ratio, 2) : "") + "</td></tr>\n";
  }
  out += R"(</tbody></table>
<script>
const table = document.getElementById('scenes');
const body = table.tBodies[0];
document.querySelectorAll('#scenes th.sort').forEach((th) => {
  let ascending = true;
  th.addEventListener('click', () => {
    const column = th.cellIndex;
    const numeric = th.dataset.type === 'number';
    const value = (row) => row.cells[column].textContent;
    const rows = Array.from(body.rows);
    rows.sort((a, b) => {
      const x = value(a), y = value(b);
      const order = numeric ? (parseFloat(x === 'inf' ? 'Infinity' : x || '-Infinity') - parseFloat(y === 'inf' ? 'Infinity' : y || '-Infinity')) : x.localeCompare(y);
      return ascending ? order : -order;
    });
    ascending = !ascending;
    rows.forEach((row) => body.appendChild(row));
  });
});
document.getElementById('filter').addEventListener('change', (event) => {
  const wanted = event.target.value;
  Array.from(body.rows).forEach((row) => { row.hidden = wanted !== '' && row.dataset.status !== wanted; });
});
</script>
</body></html>
)";
  return out;
}

/// `--expect FILE`: one scene per line, its path relative to the corpus and
/// the status it had when the file was written ("matches", "differs", …);
/// `#` starts a comment. Throws std::runtime_error with the line at fault.
std::map<std::string, std::string> read_expectations(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot open '" + file.string() + "'");
  std::map<std::string, std::string> expected;
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    line = line.substr(0, line.find('#'));
    const size_t begin = line.find_first_not_of(" \t");
    if (begin == std::string::npos) continue;
    const size_t end = line.find_first_of(" \t", begin);
    const size_t status = end == std::string::npos ? end : line.find_first_not_of(" \t", end);
    std::string status_text = status == std::string::npos ? "" : line.substr(status);
    while (!status_text.empty() && (status_text.back() == ' ' || status_text.back() == '\t' || status_text.back() == '\r'))
      status_text.pop_back();
    bool known = false;
    for (int s = 0; s <= static_cast<int>(Status::VermeerFailed); ++s) known |= status_text == to_string(static_cast<Status>(s));
    if (!known)
      throw std::runtime_error(file.string() + ":" + std::to_string(number) + ": expected a scene and a status (" +
                               "matches, differs, unsupported features, POV-Ray failed, vermeer failed)");
    expected[line.substr(begin, end - begin)] = status_text;
  }
  return expected;
}

/// What a "not rendered yet" warning names: the text between the first
/// quotes after "warning: ", or the whole message.
std::string feature_of(const std::string& warning) {
  const size_t w = warning.find("warning: ");
  const std::string message = w == std::string::npos ? warning : warning.substr(w + 9);
  const size_t open = message.find('\'');
  const size_t close = open == std::string::npos ? open : message.find('\'', open + 1);
  if (close != std::string::npos) return message.substr(open + 1, close - open - 1);
  return message.substr(0, message.find(" is not rendered"));
}

/// The figures for docs/fidelity.md: totals per folder, the features that
/// most often keep a scene from matching, and the ten worst matches by FLIP.
std::string summary_markdown(const std::vector<Row>& rows, const std::map<std::string, std::map<Status, int>>& totals) {
  std::string out = "| folder | scenes | matches | differs | unsupported features | POV-Ray failed | vermeer failed |\n"
                    "|---|---:|---:|---:|---:|---:|---:|\n";
  std::map<Status, int> sum;
  auto line = [&](const std::string& name, const std::map<Status, int>& counts) {
    int all = 0;
    std::string cells;
    for (int s = 0; s <= static_cast<int>(Status::VermeerFailed); ++s) {
      const auto it = counts.find(static_cast<Status>(s));
      const int n = it == counts.end() ? 0 : it->second;
      all += n;
      cells += ' ';
      cells += std::to_string(n);
      cells += " |";
    }
    out += "| " + name + " | " + std::to_string(all) + " |" + cells + "\n";
  };
  for (const auto& [folder, counts] : totals) {
    line(folder, counts);
    for (const auto& [s, n] : counts) sum[s] += n;
  }
  line("**all**", sum);

  std::map<std::string, int> blockers;
  for (const Row& row : rows) {
    std::set<std::string> seen;
    for (const auto& w : row.result.not_rendered) seen.insert(feature_of(w));
    for (const auto& f : seen) ++blockers[f];
  }
  std::vector<std::pair<int, std::string>> ranked;
  for (const auto& [f, n] : blockers) ranked.emplace_back(-n, f);
  std::sort(ranked.begin(), ranked.end());
  out += "\nWhat vermeer does not render yet, by the number of scenes that use it:\n\n| feature | scenes |\n|---|---:|\n";
  for (size_t i = 0; i < ranked.size() && i < 15; ++i)
    out += "| `" + ranked[i].second + "` | " + std::to_string(-ranked[i].first) + " |\n";

  std::vector<const Row*> compared;
  for (const Row& row : rows)
    if (row.result.compared) compared.push_back(&row);
  std::sort(compared.begin(), compared.end(), [](const Row* a, const Row* b) { return a->result.flip > b->result.flip; });
  out += "\nThe ten largest differences among the scenes both rendered (by mean FLIP):\n\n"
         "| scene | status | PSNR (dB) | SSIM | FLIP |\n|---|---|---:|---:|---:|\n";
  for (size_t i = 0; i < compared.size() && i < 10; ++i) {
    const CompareReport& r = compared[i]->result;
    out += "| " + compared[i]->scene + " | " + to_string(compared[i]->status) + " | " + fixed(r.psnr, 1) + " | " +
           fixed(r.ssim, 4) + " | " + fixed(r.flip, 4) + " |\n";
  }
  return out;
}

}  // namespace

int run_compare_corpus(const fs::path& corpus, const CompareRequest& settings, const PipelineContext& context) {
  if (!fs::is_directory(corpus)) {
    std::fprintf(stderr, "vermeer: error: '%s' is not a folder\n", corpus.string().c_str());
    return kExitUsage;
  }
  std::vector<fs::path> scenes;
  for (const auto& entry : fs::recursive_directory_iterator(corpus))
    if (entry.is_regular_file() && entry.path().extension() == ".pov") scenes.push_back(entry.path());
  std::sort(scenes.begin(), scenes.end());

  std::map<std::string, std::string> expected;
  if (!settings.expectations.empty()) {
    try {
      expected = read_expectations(settings.expectations);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "vermeer: error: %s\n", e.what());
      return kExitUsage;
    }
    for (const auto& [scene, status] : expected)
      if (!fs::is_regular_file(corpus / scene)) {
        std::fprintf(stderr, "vermeer: error: %s lists '%s', which is not in '%s'\n", settings.expectations.string().c_str(),
                     scene.c_str(), corpus.string().c_str());
        return kExitUsage;
      }
    std::erase_if(scenes, [&](const fs::path& p) { return !expected.count(fs::relative(p, corpus).string()); });
  }
  const fs::path out = settings.output_dir.empty() ? fs::path("corpus-compare") : settings.output_dir;
  fs::create_directories(out);

  std::vector<Row> rows(scenes.size());
  for (size_t i = 0; i < scenes.size(); ++i) {
    const fs::path relative = fs::relative(scenes[i], corpus);
    rows[i].scene = relative.string();
    rows[i].folder = relative.has_parent_path() ? relative.begin()->string() : std::string(".");
    rows[i].report = fs::path(relative).replace_extension("").string();
  }

  // Scenes are independent: `jobs` workers take the next one as they come
  // free. Each renderer still uses every core, so with more than one job
  // the timings are shared-machine timings (the report says how many).
  std::atomic<size_t> next{0}, done{0};
  std::atomic<bool> write_failed{false};
  std::mutex console;
  auto worker = [&] {
    for (size_t i; (i = next++) < scenes.size() && !write_failed;) {
      Row& row = rows[i];
      CompareRequest request = settings;
      request.scene = scenes[i];
      request.output_dir = out / row.report;
      // A corpus needs a notion of "matches" even when no bound is given.
      if (!request.min_psnr) request.min_psnr = 30.0;
      if (!request.min_ssim) request.min_ssim = 0.95;
      if (!compare_scene(request, context, row.result)) {
        write_failed = true;
        return;
      }
      row.status = classify(row.result);
      const std::lock_guard lock(console);
      std::fprintf(stderr, "[%zu/%zu] %s: %s\n", ++done, scenes.size(), row.scene.c_str(), to_string(row.status));
    }
  };
  const int jobs = std::clamp<int>(settings.jobs, 1, static_cast<int>(std::max<size_t>(1, scenes.size())));
  std::vector<std::thread> workers;
  for (int j = 1; j < jobs; ++j) workers.emplace_back(worker);
  worker();
  for (auto& w : workers) w.join();
  if (write_failed) return kExitSceneError;

  std::map<std::string, std::map<Status, int>> totals;
  nlohmann::json all = nlohmann::json::array();
  bool all_within = true;
  for (const Row& row : rows) {
    if (row.status == Status::Differs || row.status == Status::Unsupported) all_within = false;
    ++totals[row.folder][row.status];
    nlohmann::json j = to_json(row.result);
    j["scene"] = row.scene;
    j["status"] = to_string(row.status);
    j["jobs"] = jobs;
    all.push_back(j);
  }
  std::ofstream(out / "corpus.json") << all.dump(2) << "\n";
  std::ofstream(out / "index.html") << index_html(rows, totals);
  std::ofstream(out / "summary.md") << summary_markdown(rows, totals);
  std::map<Status, int> sum;
  for (const auto& [folder, counts] : totals)
    for (const auto& [status, n] : counts) sum[status] += n;
  std::fprintf(stderr, "%zu scenes:", scenes.size());
  for (const auto& [status, n] : sum) std::fprintf(stderr, " %d %s;", n, to_string(status));
  std::fprintf(stderr, "\nIndex: %s\n", (out / "index.html").string().c_str());
  if (expected.empty()) return all_within ? kExitOk : kExitSceneError;

  // With expectations, only a scene that matched and no longer does fails
  // the run; other changes are news to write into the file.
  bool regressed = false;
  for (const Row& row : rows) {
    const std::string& was = expected[row.scene];
    const std::string now = to_string(row.status);
    if (was == now) continue;
    const bool lost_match = was == to_string(Status::Matches);
    regressed |= lost_match;
    std::fprintf(stderr, "%s: %s: expected '%s', now '%s'%s\n", lost_match ? "REGRESSED" : "changed", row.scene.c_str(),
                 was.c_str(), now.c_str(), lost_match ? "" : " (update the expectations)");
  }
  return regressed ? kExitSceneError : kExitOk;
}

}  // namespace vermeer::cli
