#pragma once
// Renders for the robustness suite: a scene in POV-Ray's language through
// lang and the kernel in this process (the film in linear double, the ray
// statistics, the warnings), and the same file through POV-Ray 3.7
// (Debian's povray) for the side-by-side figures of docs/robustness.md.
// Images of both land in <build>/test-artifacts/robustness/.

#include "compare/image_metrics.hpp"
#include "kernel_test_support.hpp"
#include "process.hpp"

#include <vermeer/kernel/error.hpp>
#include <vermeer/kernel/image_output.hpp>
#include <vermeer/kernel/renderer.hpp>
#include <vermeer/lang/load.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <unistd.h>
#include <utility>
#include <vector>

namespace vermeer::robustness {

namespace fs = std::filesystem;

struct Rendered {
  bool ok = false;                  ///< parsed, built and rendered
  std::string messages;             ///< warnings and errors as the command line prints them
  Film film;
  RenderStatistics stats;
  compare::RgbImage image;          ///< 8-bit sRGB as the PNG would store it, in [0,1]
  std::size_t non_finite_pixels = 0;  ///< film pixels whose mean is NaN or infinite
};

inline fs::path artifacts() {
  const fs::path p = fs::path(VERMEER_BINARY_DIR) / "test-artifacts" / "robustness";
  fs::create_directories(p);
  return p;
}

inline compare::RgbImage to_image(const Film& film, double assumed_gamma) {
  compare::RgbImage image;
  image.width = film.width();
  image.height = film.height();
  image.values.resize(static_cast<std::size_t>(image.width) * image.height * 3);
  OutputOptions o;
  o.assumed_gamma = assumed_gamma;
  for (int y = 0; y < film.height(); ++y)
    for (int x = 0; x < film.width(); ++x) {
      const Rgb c = film.mean(x, y);
      for (int i = 0; i < 3; ++i) image.at(x, y, i) = static_cast<float>(encode_channel(c[i], o) / 255.0);
    }
  return image;
}

/// The suite's scenes are POV-Ray 3.7 scenes with a linear working space,
/// so that both renderers encode the same values the same way.
inline std::string as_povray_37(const std::string& text) {
  if (text.find("#version") != std::string::npos) return text;
  std::string out = "#version 3.7;\nglobal_settings { assumed_gamma 1 }\n";
  out += text;
  return out;
}

/// Renders `text` (a whole scene) at width x height; `name` names the
/// artifact image (empty: none written).
inline Rendered render_scene(const std::string& scene_text, int width, int height, const std::string& name = {},
                             RenderOptions options = {}) {
  const std::string text = as_povray_37(scene_text);
  Rendered r;
  if (!name.empty()) std::ofstream(artifacts() / (name + ".pov")) << text;
  lang::LoadOptions load;
  load.plugins = &test::plugins().catalog();
  load.library_paths.push_back(lang::default_library_path());
  load.image_width = width;
  load.image_height = height;
  load.console = [&](const std::string& s) { r.messages += s; };
  lang::LoadResult loaded = lang::load_scene_text(text, name.empty() ? "scene.pov" : name + ".pov", load);
  for (const auto& d : loaded.diagnostics) r.messages += lang::format(d);
  if (!loaded.ok()) return r;
  options.width = width;
  options.height = height;
  try {
    auto scene = build_scene(*loaded.scene, test::plugins(), options);
    for (const auto& w : scene->build_statistics().warnings) r.messages += w + "\n";
    r.film = scene->render(options, r.stats);
  } catch (const KernelError& e) {
    // As the command line reports it (file:line:column: error: ...).
    if (e.where().known()) {
      r.messages += e.where().file;
      r.messages += ':';
      r.messages += std::to_string(e.where().line);
      r.messages += ':';
      r.messages += std::to_string(e.where().column);
      r.messages += ": ";
    }
    r.messages += "error: ";
    r.messages += e.what();
    r.messages += '\n';
    return r;
  }
  r.ok = true;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const Rgb c = r.film.mean(x, y);
      if (!std::isfinite(c.x) || !std::isfinite(c.y) || !std::isfinite(c.z)) ++r.non_finite_pixels;
    }
  r.image = to_image(r.film, loaded.scene->globals.assumed_gamma);
  if (!name.empty()) compare::write_rgb_image(r.image, artifacts() / (name + "-vermeer.png"));
  return r;
}

/// POV-Ray 3.7's render of the same text, or nothing when povray is not
/// installed or fails (it is only ever shown beside ours, never asserted).
inline std::optional<compare::RgbImage> render_povray(const std::string& text, int width, int height,
                                                      const std::string& name) {
  const fs::path work = fs::temp_directory_path() / ("vermeer-robustness-" + name + "-" + std::to_string(getpid()));
  fs::create_directories(work);
  { std::ofstream(work / "scene.pov") << as_povray_37(text); }
  const auto result = cli::run_process({"povray", "+Iscene.pov", "+Opovray.png", "+W" + std::to_string(width),
                                        "+H" + std::to_string(height), "-D", "+FN", "-GA"},
                                       work);
  std::optional<compare::RgbImage> image;
  if (result.exit_code == 0 && fs::exists(work / "povray.png")) {
    image = compare::read_rgb_image(work / "povray.png");
    fs::copy_file(work / "povray.png", artifacts() / (name + "-povray.png"), fs::copy_options::overwrite_existing);
  }
  fs::remove_all(work);
  return image;
}

/// Ours (left) and POV-Ray's (right) in one image,
/// <artifacts>/<name>-side-by-side.png, for docs/robustness.md.
inline void write_side_by_side(const std::string& name, const compare::RgbImage& ours,
                               const std::optional<compare::RgbImage>& theirs) {
  if (!theirs || theirs->width != ours.width || theirs->height != ours.height) return;
  const int gap = 4;
  compare::RgbImage both;
  both.width = 2 * ours.width + gap;
  both.height = ours.height;
  both.values.assign(static_cast<std::size_t>(both.width) * both.height * 3, 1.0f);
  for (int y = 0; y < ours.height; ++y)
    for (int x = 0; x < ours.width; ++x)
      for (int c = 0; c < 3; ++c) {
        both.at(x, y, c) = ours.at(x, y, c);
        both.at(x + ours.width + gap, y, c) = theirs->at(x, y, c);
      }
  compare::write_rgb_image(both, artifacts() / (name + "-side-by-side.png"));
}

/// Isolated pixels: ones whose colour differs by more than `threshold` (in
/// any channel) from every one of their eight neighbours while those agree
/// among themselves (all within `threshold` of the first) - acne,
/// speckles, single-pixel holes in an even surface; a corner pixel of a
/// staircase edge, whose neighbours differ, is not one. Border pixels are
/// not judged.
inline std::vector<std::pair<int, int>> speckle_positions(const compare::RgbImage& image, double threshold = 0.1) {
  std::vector<std::pair<int, int>> found;
  for (int y = 1; y + 1 < image.height; ++y)
    for (int x = 1; x + 1 < image.width; ++x) {
      bool isolated = true;
      for (int dy = -1; dy <= 1 && isolated; ++dy)
        for (int dx = -1; dx <= 1 && isolated; ++dx) {
          if (dx == 0 && dy == 0) continue;
          double diff = 0;
          for (int c = 0; c < 3; ++c)
            diff = std::max(diff, static_cast<double>(std::abs(image.at(x, y, c) - image.at(x + dx, y + dy, c))));
          if (diff <= threshold) isolated = false;
        }
      for (int dy = -1; dy <= 1 && isolated; ++dy)
        for (int dx = -1; dx <= 1 && isolated; ++dx) {
          if (dx == 0 && dy == 0) continue;
          for (int c = 0; c < 3; ++c)
            if (std::abs(image.at(x + dx, y + dy, c) - image.at(x - 1, y - 1, c)) > threshold) isolated = false;
        }
      if (isolated) found.emplace_back(x, y);
    }
  return found;
}

inline std::size_t speckles(const compare::RgbImage& image, double threshold = 0.1) {
  return speckle_positions(image, threshold).size();
}

/// "(x, y) (x, y) ..." for failure messages.
inline std::string where_speckles(const compare::RgbImage& image) {
  std::string out;
  for (const auto& [x, y] : speckle_positions(image)) {
    // Appended piecewise: GCC 12 warns falsely (-Wrestrict) on "(" + string.
    out += '(';
    out += std::to_string(x);
    out += ", ";
    out += std::to_string(y);
    out += ") ";
  }
  return out;
}

/// Pixels of exactly this colour (8-bit).
inline std::size_t pixels_of(const compare::RgbImage& image, float r, float g, float b) {
  std::size_t count = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (std::abs(image.at(x, y, 0) - r) < 0.5 / 255 && std::abs(image.at(x, y, 1) - g) < 0.5 / 255 &&
          std::abs(image.at(x, y, 2) - b) < 0.5 / 255)
        ++count;
  return count;
}

}  // namespace vermeer::robustness
