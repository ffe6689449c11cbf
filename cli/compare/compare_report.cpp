#include "compare_report.hpp"

#include "../html_escape.hpp"

#include <cmath>
#include <cstdio>

namespace vermeer::cli {
namespace {

nlohmann::json run_json(const RendererRun& r) {
  return {{"name", r.name},       {"ok", r.ok},
          {"exit_code", r.exit_code}, {"timed_out", r.timed_out},
          {"seconds", r.wall_seconds}, {"peak_memory_kib", r.peak_memory_kib},
          {"image", r.image},     {"log_tail", r.log_tail},
          {"cached", r.cached}};
}

std::string number(double v, const char* format) {
  if (std::isinf(v)) return "∞";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, v);
  return buffer;
}

}  // namespace

nlohmann::json to_json(const CompareReport& r) {
  nlohmann::json j = {{"scene", r.scene},
                      {"switches", r.switches},
                      {"width", r.width},
                      {"height", r.height},
                      {"povray", run_json(r.povray)},
                      {"vermeer", run_json(r.vermeer)},
                      {"compared", r.compared},
                      {"not_rendered", r.not_rendered},
                      {"within_bounds", r.within_bounds}};
  if (r.compared) {
    // JSON has no infinity: identical images report psnr null and identical true.
    j["identical"] = std::isinf(r.psnr);
    j["psnr"] = std::isinf(r.psnr) ? nlohmann::json() : nlohmann::json(r.psnr);
    j["ssim"] = r.ssim;
    j["share_of_pixels_off"] = r.share_off;
    j["off_threshold"] = r.off_threshold;
    j["flip"] = r.flip;
  }
  if (r.povray.ok && r.vermeer.ok && r.vermeer.wall_seconds > 0)
    j["time_ratio_povray_over_vermeer"] = r.povray.wall_seconds / r.vermeer.wall_seconds;
  if (r.min_psnr > 0) j["bounds"]["min_psnr"] = r.min_psnr;
  if (r.min_ssim > 0) j["bounds"]["min_ssim"] = r.min_ssim;
  if (r.max_flip < 1) j["bounds"]["max_flip"] = r.max_flip;
  return j;
}

std::string to_html(const CompareReport& r) {
  std::string rows;
  auto row = [&](const std::string& name, const std::string& value) {
    rows += "<tr><th>" + html_escape(name) + "</th><td>" + html_escape(value) + "</td></tr>\n";
  };
  if (r.compared) {
    row("PSNR", number(r.psnr, "%.2f dB"));
    row("SSIM", number(r.ssim, "%.4f"));
    row("pixels off by more than " + number(r.off_threshold, "%.2g"), number(100 * r.share_off, "%.2f %%"));
    row("FLIP (mean; 0 = indistinguishable, 1 = opposite)", number(r.flip, "%.4f"));
  } else {
    row("comparison", "not possible: a renderer failed or the sizes differ");
  }
  for (const RendererRun* run : {&r.povray, &r.vermeer}) {
    row(run->name + " time",
        run->ok ? number(run->wall_seconds, "%.3f s") + (run->cached ? " (cached from an earlier run)" : "") : "failed");
    row(run->name + " peak memory", number(static_cast<double>(run->peak_memory_kib) / 1024.0, "%.1f MiB"));
  }
  if (r.povray.ok && r.vermeer.ok && r.vermeer.wall_seconds > 0)
    row("time ratio POV-Ray / vermeer", number(r.povray.wall_seconds / r.vermeer.wall_seconds, "%.2f"));
  std::string missing;
  for (const auto& w : r.not_rendered) missing += "<li>" + html_escape(w) + "</li>\n";
  if (missing.empty()) missing = "<li>none</li>\n";

  std::string images;
  if (r.compared) {
    images = R"(<h2>Side by side</h2>
<div class="pair"><figure><img id="left" src="povray.png" alt="POV-Ray's render"><figcaption>POV-Ray 3.7</figcaption></figure>
<figure><img src="vermeer.png" alt="vermeer's render"><figcaption>vermeer</figcaption></figure>
<figure><img src="difference.png" alt="difference heat map"><figcaption>difference (black: equal; yellow: 0.25 or more)</figcaption></figure>
<figure><img src="flip.png" alt="FLIP error map"><figcaption>FLIP: what a viewer notices (black: nothing; pale yellow: everything)</figcaption></figure></div>
<h2>Slider</h2>
<div class="slider" id="slider"><img src="vermeer.png" alt="vermeer's render, under the slider">
<div class="top" id="top"><img src="povray.png" alt="POV-Ray's render, over the slider"></div></div>
<p><input type="range" id="split" min="0" max="100" value="50" aria-label="split"> left: POV-Ray, right: vermeer</p>
<script>
const split = document.getElementById('split');
const overlay = document.getElementById('top');
function update() { overlay.style.width = split.value + '%'; }
split.addEventListener('input', update);
update();
</script>)";
  } else {
    for (const RendererRun* run : {&r.povray, &r.vermeer})
      if (!run->ok) images += "<h2>" + html_escape(run->name) + " failed</h2><pre>" + html_escape(run->log_tail) + "</pre>\n";
  }

  return R"(<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>vermeer compare: )" +
         html_escape(r.scene) + R"(</title>
<style>
body { font-family: sans-serif; margin: 2em; color: #222; }
table { border-collapse: collapse; } th, td { padding: 0.2em 1em; text-align: left; border-bottom: 1px solid #ddd; }
.pair { display: flex; gap: 1em; flex-wrap: wrap; } figure { margin: 0; } img { image-rendering: pixelated; }
.slider { position: relative; display: inline-block; } .slider .top { position: absolute; top: 0; left: 0; overflow: hidden; }
.slider .top img { display: block; } .slider > img { display: block; }
.status { font-weight: bold; }
</style></head><body>
<h1>)" + html_escape(r.scene) + R"(</h1>
<p class="status">)" + (r.within_bounds ? std::string("within the bounds given") : std::string("OUTSIDE the bounds given")) +
         R"(</p>
<table>
)" + rows + R"(</table>
<h2>Not rendered by vermeer yet</h2>
<ul>
)" + missing + "</ul>\n" + images + "\n</body></html>\n";
}

}  // namespace vermeer::cli
