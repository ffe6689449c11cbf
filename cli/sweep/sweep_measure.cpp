#include "sweep_measure.hpp"

#include "sweep_parameter.hpp"

#include <vermeer/kernel/error.hpp>
#include <vermeer/kernel/image_io.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace vermeer::cli::sweep {

LinearImage film_means(const Film& film) {
  LinearImage image;
  image.width = film.width();
  image.height = film.height();
  image.rgb.reserve(static_cast<size_t>(image.width) * static_cast<size_t>(image.height) * 3);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const Rgb m = film.mean(x, y);
      image.rgb.insert(image.rgb.end(), {m.x, m.y, m.z});
    }
  return image;
}

namespace {

/// The sRGB transfer curve undone (IEC 61966-2-1).
double srgb_to_linear(double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); }

}  // namespace

LinearImage read_reference(const std::filesystem::path& path, double assumed_gamma, bool gamma_correction) {
  FloatImage file;
  try {
    file = read_image_file(path);
  } catch (const KernelError& e) {
    throw SweepError(std::string("the reference image: ") + e.what());
  }
  if (file.channels < 1) throw SweepError("the reference image '" + path.string() + "' has no channels");
  LinearImage image;
  image.width = file.width;
  image.height = file.height;
  image.rgb.reserve(static_cast<size_t>(file.width) * static_cast<size_t>(file.height) * 3);
  const size_t channels = static_cast<size_t>(file.channels);
  for (size_t p = 0; p < static_cast<size_t>(file.width) * static_cast<size_t>(file.height); ++p)
    for (size_t c = 0; c < 3; ++c) {
      double v = file.pixels[p * channels + (channels >= 3 ? c : 0)];
      if (gamma_correction) {
        v = file.file_gamma <= 0 ? srgb_to_linear(v) : std::pow(std::max(v, 0.0), file.file_gamma);
        if (assumed_gamma > 0 && assumed_gamma != 1.0) v = std::pow(std::max(v, 0.0), 1.0 / assumed_gamma);
      }
      image.rgb.push_back(v);
    }
  return image;
}

double rmse(const LinearImage& a, const LinearImage& b) {
  if (a.width != b.width || a.height != b.height)
    throw SweepError("the reference is " + std::to_string(b.width) + " x " + std::to_string(b.height) +
                     " pixels, the render " + std::to_string(a.width) + " x " + std::to_string(a.height));
  double sum = 0;
  for (size_t i = 0; i < a.rgb.size(); ++i) sum += (a.rgb[i] - b.rgb[i]) * (a.rgb[i] - b.rgb[i]);
  return a.rgb.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(a.rgb.size()));
}

}  // namespace vermeer::cli::sweep
