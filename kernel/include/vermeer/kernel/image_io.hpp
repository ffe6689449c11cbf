#pragma once
// Image files in and out, through the image-file module that holds
// OpenImageIO (PNG output excepted: libpng writes it, without the module).
// preload_image_io() starts loading the module on a background thread, so
// its start-up overlaps other work instead of preceding main(); the command
// line asks for it through prepare_image_output() as the render starts.

#include <filesystem>
#include <vector>

namespace vermeer {

/// Starts loading the module in the background; returns at once. Safe to
/// call more than once and from any thread.
void preload_image_io();

struct FloatImage {
  int width = 0, height = 0, channels = 0;
  std::vector<float> pixels;  ///< row-major from the top row, channels interleaved; alpha unassociated
  double file_gamma = 0.0;    ///< the file's transfer curve: 0 sRGB, else a power law (1: linear)
  int bits_per_sample = 8;    ///< the file's depth per channel (32: floating point)
  /// A palette PNG's indices, one per pixel from the top row; empty for
  /// other files (pixels then hold the palette's colours).
  std::vector<unsigned char> palette_indices;
};

/// Any image OpenImageIO reads, as floats (8-bit values scaled to [0,1]).
/// Throws KernelError naming the file; also for an image of more pixels
/// than the input-image limit, found from its header before any pixel is
/// read (a hostile file cannot make the reader allocate gigabytes).
FloatImage read_image_file(const std::filesystem::path& path);

/// The most pixels read_image_file accepts in one image (image maps, height
/// fields); 0: no limit. Process-wide, like the image module itself: the
/// command line sets it from --max-image-pixels. Default 2^26.
void set_input_image_pixel_limit(unsigned long long pixels);
unsigned long long input_image_pixel_limit();

/// Writes values in [0,1] as 8 bits per channel, the format chosen by the
/// extension (PNG with no gamma chunk). Throws KernelError naming the file. (Renders go through
/// write_image in image_output.hpp, which adds gamma and the safe rename.)
void write_image_file(const std::filesystem::path& path, const FloatImage& image);

}  // namespace vermeer
