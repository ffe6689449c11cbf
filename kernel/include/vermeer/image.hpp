#pragma once
// An image file's pixels as a plugin receives them (VM_PARAM_IMAGE): the
// language finds the file, the kernel reads it through its image-file
// module (OpenImageIO), and the plugin gets the values, never a library.

#include <memory>
#include <vector>

namespace vermeer {

struct Image {
  int width = 0, height = 0, channels = 0;
  int bits_per_sample = 8;  ///< the file's depth per channel (32: floating point)
  /// Row-major from the top row, channels interleaved (grey, grey + alpha,
  /// rgb or rgba), the file's values scaled to [0, 1] with no transfer curve
  /// applied (8-bit 255 is 1).
  std::vector<float> pixels;
  /// A palette file's indices, one per pixel from the top row; empty for
  /// other files (whose pixels then hold the palette's colours).
  std::vector<unsigned char> palette_indices;

  float at(int x, int y, int channel) const {
    return pixels[(static_cast<std::size_t>(y) * width + x) * channels + channel];
  }
};

/// Immutable and shared: copies of a plugin's parameters share the pixels.
using ImageRef = std::shared_ptr<const Image>;

}  // namespace vermeer
