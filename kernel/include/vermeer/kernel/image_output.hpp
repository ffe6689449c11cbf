#pragma once
// Writes a film in the format its file's extension names: PNG with libpng,
// the others (EXR, TIFF, JPEG, ...) with OpenImageIO; encoded with POV-Ray 3.7's gamma
// rules: scene colours are in assumed_gamma space, the file is written in
// the file's own gamma (sRGB by default).

#include <vermeer/kernel/film.hpp>

#include <filesystem>

namespace vermeer {

struct OutputOptions {
  double assumed_gamma = 1.0;  ///< from the scene description's globals
  /// False: write values as they are, with no gamma decoding or encoding
  /// (POV-Ray 3.7 on a pre-3.7 scene without assumed_gamma).
  bool gamma_correction = true;
  /// The file's gamma; <= 0 means the sRGB transfer curve (POV-Ray's
  /// default File_Gamma). Float formats (EXR, HDR) are always linear.
  double file_gamma = 0.0;
  bool alpha = false;          ///< write an alpha channel (POV-Ray +UA)
  int bits_per_channel = 8;    ///< 8 or 16 for integer formats
  int threads = 0;             ///< threads converting samples to file values (0: all cores)
};

/// Writes to a temporary file beside `path`, then renames it over `path`,
/// so an existing file is never half-overwritten. Throws KernelError on
/// failure, leaving any existing file untouched.
void write_image(const Film& film, const std::filesystem::path& path, const OutputOptions& options);

/// Starts loading, in the background, what writing to `path` will need:
/// the OpenImageIO module for formats other than PNG, nothing for PNG.
void prepare_image_output(const std::filesystem::path& path);

/// The 8-bit value POV-Ray would store for a linear scene value (for tests).
double encode_channel(double value, const OutputOptions& options);

}  // namespace vermeer
