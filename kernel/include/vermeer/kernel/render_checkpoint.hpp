#pragma once
// A render that can stop and go on later (POV-Ray 3.7's Continue_Trace,
// `+C`): the film so far and which units of work are finished. The image
// is cut into square units (the tiles; the 32-pixel blocks of
// antialiasing method 1); a unit is always rendered whole, and its
// pixels depend only on the scene, the settings and the pixel positions
// (the sampler is deterministic), so rendering the missing units into a
// restored film ends with exactly the film an uninterrupted render makes.

#include <vermeer/kernel/film.hpp>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace vermeer {

/// A rectangle of pixels, [x0, x1) x [y0, y1); (0, 0) is the top-left pixel.
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;

  bool empty() const { return x1 <= x0 || y1 <= y0; }
  bool contains(int x, int y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
  PixelRect intersect(const PixelRect& o) const {
    return {std::max(x0, o.x0), std::max(y0, o.y0), std::min(x1, o.x1), std::min(y1, o.y1)};
  }
  bool operator==(const PixelRect&) const = default;
};

struct RenderCheckpoint {
  Film film;                       ///< empty until the render starts
  int unit_size = 0;               ///< a unit's side in pixels
  int units_x = 0, units_y = 0;
  std::vector<uint8_t> finished;   ///< per unit, rows of units from the top
  /// False when the sampling cannot be continued unit by unit (progressive
  /// rendering refines the whole image each round).
  bool resumable = true;

  int unit_count() const { return units_x * units_y; }
  int finished_count() const;
  bool complete() const { return finished_count() == unit_count(); }
  /// Unit u's pixels, clipped to the film.
  PixelRect unit_rect(int u) const;
};

/// Saves the checkpoint with `fingerprint` (the caller's hash of the scene
/// and the settings that shape the image); written to a temporary file and
/// renamed, so an older checkpoint is never half-replaced. Throws
/// KernelError when it cannot be written.
void write_checkpoint(const RenderCheckpoint& checkpoint, uint64_t fingerprint, const std::filesystem::path& path);

/// The same as bytes (for sending between processes), and back. Throws
/// KernelError naming `what` when the bytes are not a checkpoint, are
/// damaged or carry another fingerprint.
std::string checkpoint_bytes(const RenderCheckpoint& checkpoint, uint64_t fingerprint);
RenderCheckpoint checkpoint_from_bytes(const std::string& bytes, uint64_t fingerprint, const std::string& what);

/// Takes the units `from` finished into `into` (of the same layout; throws
/// KernelError otherwise).
void merge_checkpoint(RenderCheckpoint& into, const RenderCheckpoint& from);

/// One finished unit's pixels as bytes, with the image's layout (to pass
/// a unit on as soon as it is done), and into another checkpoint, marking
/// it finished there; a checkpoint with no film yet takes the unit's
/// layout. Throws KernelError naming `what` when the bytes are not a unit
/// or are one of another layout.
std::string unit_bytes(const RenderCheckpoint& checkpoint, int unit);
void merge_unit_bytes(RenderCheckpoint& into, const std::string& bytes, const std::string& what);

/// Reads a checkpoint back. Throws KernelError naming the file when it
/// cannot be read, is damaged or truncated, or was written with another
/// fingerprint (another scene or other settings).
RenderCheckpoint read_checkpoint(const std::filesystem::path& path, uint64_t fingerprint);

}  // namespace vermeer
