#pragma once
// What an interrupted render leaves beside its image, and how a resumed
// render knows it may use it: the state file's name, the fingerprint of
// the scene and the settings it belongs to, and the partial image.

#include <vermeer/kernel/render_checkpoint.hpp>
#include <vermeer/kernel/renderer.hpp>

#include <cstdint>
#include <filesystem>
#include <utility>
#include <string>
#include <vector>

namespace vermeer::cli {

/// `scene.png` keeps its state in `scene.png.state`.
std::filesystem::path state_path(const std::filesystem::path& image);

/// Everything that shapes the image: the scene's text and include files
/// (their digest), the clock and declares, the image size, the region
/// and every sampling setting. A resumed render must agree on all of it.
std::uint64_t render_fingerprint(std::uint64_t source_digest, const RenderOptions& options, double clock,
                                 const std::vector<std::pair<std::string, double>>& declares);

/// The film as it is, with the units not rendered yet chequered in two
/// dark greys (and transparent, where alpha is written), so a partial
/// image shows at a glance what is missing.
Film partial_image(const RenderCheckpoint& checkpoint, const PixelRect& region);

}  // namespace vermeer::cli
