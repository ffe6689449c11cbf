#pragma once
// image_map: a bitmap laid onto pattern space (POV-Ray 3.7 documentation
// "Image Map", "The map_type Option", "The interpolate Option";
// imageutil.cpp's image_map, map_pos, the four mappers and the
// interpolations).

#include <vermeer/description/scene.hpp>
#include <vermeer/description/texture.hpp>

#include <memory>
#include <vector>

namespace vermeer {

/// An image file read once, its colours in the scene's working gamma and
/// its alpha as transmit (1 - alpha), every pixel as filter and transmit.
class ImageMapImage {
 public:
  /// Reads the file (cached by path and gamma, so copies of a texture
  /// share it). Throws KernelError at the image_map when it cannot be read.
  static std::shared_ptr<const ImageMapImage> load(const description::ImageMap& map,
                                                   const description::GlobalSettings& globals);
  /// From pixels already in working gamma: width * height * 5 floats
  /// (red, green, blue, filter, transmit), rows from the top.
  ImageMapImage(int width, int height, std::vector<float> rgbft, std::vector<short> indices = {});

  int width() const { return width_; }
  int height() const { return height_; }
  /// The pixel at column x, row y from the top.
  Color5 pixel(int x, int y) const;
  /// Its palette index, or -1 when the image has no palette (or was read
  /// without `use_index`).
  int index(int x, int y) const {
    return indices_.empty() ? -1 : indices_[static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x)];
  }

 private:
  int width_, height_;
  std::vector<float> rgbft_;
  std::vector<short> indices_;
};

/// map_pos: the point in pattern space to image coordinates (x across, y
/// down from the top row, wrapped into the image), or false where a `once`
/// image does not reach.
bool image_map_position(const description::ImageMap& map, const ImageMapImage& image, const Vec3& p, double& x,
                        double& y);

/// image_colour_at: the colour at image coordinates with the map's
/// interpolation; `index` gets the (interpolated) palette index, or -1.
Color5 image_map_sample(const description::ImageMap& map, const ImageMapImage& image, double x, double y, int& index);

/// The palette of an indexed PNG file (its PLTE chunk, when its colour type
/// is 3), as 0xRRGGBB per entry; empty for any other file.
std::vector<unsigned> png_palette(const std::string& file);

/// The image's colour at a point in pattern space: the point mapped to
/// the image by map_type, sampled with the interpolation, filter all and
/// transmit all added; outside a `once` image, clear (POV-Ray's white of
/// transmit 1).
Color5 image_map_color(const description::ImageMap& map, const ImageMapImage& image, const Vec3& p);

}  // namespace vermeer
