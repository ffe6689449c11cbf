#pragma once
// PNG files written with libpng, in the kernel itself rather than through
// the OpenImageIO module. Debian 12's OpenImageIO brings some 260 shared
// libraries whose loading costs 0.6-0.7 s of CPU per process (measured in
// docs/performance.md, "The image module's cost"), as much as POV-Ray spends
// tracing a 640 x 480 reference scene; PNG, the default output and the
// format every comparison with POV-Ray uses, does not need any of them.
// libpng is the library OpenImageIO writes PNG with.

#include <cstdint>
#include <string>
#include <filesystem>

namespace vermeer {

/// How the file says its values are encoded (PNG 1.2, sections 4.2.2.x).
enum class PngTransfer {
  unstated,  ///< no chunk (POV-Ray 3.7 without gamma correction)
  srgb,      ///< sRGB with its gAMA and cHRM fallbacks
  power,     ///< gAMA of 1 / gamma
};

struct PngPixels {
  int width = 0, height = 0;
  int channels = 3;             ///< 1 grey, 2 grey + alpha, 3 RGB, 4 RGBA
  int bits = 8;                 ///< 8: uint8_t samples, 16: uint16_t samples in host order
  const void* samples = nullptr;  ///< row-major from the top row, channels interleaved
};

/// Writes `pixels` to `path`. Returns an empty string, or why it failed
/// (the caller owns the file's removal and the message's wording).
std::string write_png(const std::filesystem::path& path, const PngPixels& pixels, PngTransfer transfer,
                      double gamma = 0.0);

/// True when write_png writes this destination (its extension is .png,
/// in any case).
bool is_png_path(const std::filesystem::path& path);

}  // namespace vermeer
