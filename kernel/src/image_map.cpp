#include "image_map.hpp"

#include "gamma.hpp"

#include <vermeer/kernel/error.hpp>
#include <vermeer/kernel/image_io.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <map>
#include <unordered_map>
#include <mutex>
#include <string>
#include <tuple>

namespace vermeer {
namespace {

constexpr double kEpsilon = 1.0e-10;  // POV-Ray's EPSILON

/// The sRGB curve, encoded to linear (IEC 61966-2-1).
double srgb_decode(double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); }

/// POV-Ray's wrap(): into [0, limit), negative values from the top.
double wrap(double v, double limit) {
  double r = std::fmod(v, limit);
  if (r < 0.0) r += limit;
  return r >= limit ? 0.0 : r;
}

/// The angle about the y axis from +x toward +z, in [0, 2 pi): POV-Ray's
/// acos form, which the mappers share.
double angle_about_y(double x, double z, double len) {
  if (z == 0.0) return x > 0 ? 0.0 : kPi;
  const double theta = std::acos(x / len);
  return z < 0.0 ? 2.0 * kPi - theta : theta;
}

/// map_type's mapper: the point to image coordinates (before offset and
/// wrapping), or false where a `once` image does not reach.
bool map_point(const description::ImageMap& m, double w, double h, const Vec3& p, double& u, double& v) {
  u = v = 0.0;
  switch (m.map_type) {
    case 1: {  // spherical
      const double len = glm::length(p);
      if (len == 0.0) return false;
      const Vec3 d = p / len;
      const double phi = 0.5 + std::asin(std::clamp(d.y, -1.0, 1.0)) / kPi;
      const double r = std::sqrt(d.x * d.x + d.z * d.z);
      const double theta = r == 0.0 ? 0.0 : angle_about_y(d.x, d.z, r) / (2.0 * kPi);
      u = theta * w;
      v = phi * h;
      return true;
    }
    case 2: {  // cylindrical
      if (m.once && (p.y < 0.0 || p.y > 1.0)) return false;
      v = std::fmod(p.y * h, h);
      const double r = std::sqrt(p.x * p.x + p.z * p.z);
      if (glm::length(p) == 0.0 || r == 0.0) return false;
      u = angle_about_y(p.x, p.z, r) / (2.0 * kPi) * w;
      return true;
    }
    case 5: {  // torus, major radius 1
      const double len = std::sqrt(p.x * p.x + p.z * p.z);
      if (len == 0.0) return false;
      const double theta = -angle_about_y(p.x, p.z, len);
      const double x = len - 1.0;
      const double len2 = std::sqrt(x * x + p.y * p.y);
      double phi = std::acos(std::clamp(-x / len2, -1.0, 1.0));
      if (p.y > 0.0) phi = 2.0 * kPi - phi;
      u = -theta / (2.0 * kPi) * w;
      v = phi / (2.0 * kPi) * h;
      return true;
    }
    default:  // planar: x across, y up (POV-Ray's gradient <1, -1, 0>)
      if (m.once && (p.x < 0.0 || p.x > 1.0 || p.y < 0.0 || p.y > 1.0)) return false;
      u = std::fmod(p.x * w, w);
      v = std::fmod(p.y * h, h);
      return true;
  }
}

/// The pixel holding image coordinates (x, y): wrapped, or for `once`
/// clamped to the edge.
void pixel_of(const description::ImageMap& m, const ImageMapImage& img, double x, double y, int& ix, int& iy) {
  const int w = img.width(), h = img.height();
  if (m.once) {
    ix = x < 0.0 ? 0 : x >= w ? w - 1 : static_cast<int>(x);
    iy = y < 0.0 ? 0 : y >= h ? h - 1 : static_cast<int>(y);
  } else {
    ix = std::min(w - 1, static_cast<int>(wrap(x, w)));
    iy = std::min(h - 1, static_cast<int>(wrap(y, h)));
  }
}

/// One pixel at image coordinates, with filter all and transmit all
/// added (no_interpolation).
Color5 pixel_at(const description::ImageMap& m, const ImageMapImage& img, double x, double y) {
  int ix, iy;
  pixel_of(m, img, x, y, ix, iy);
  Color5 c = img.pixel(ix, iy);
  c.filter += m.filter_all;
  c.transmit += m.transmit_all;
  return c;
}

Color5 weighted(const Color5 (&c)[4], const double (&f)[4]) {
  Color5 out{};
  for (int i = 0; i < 4; ++i) {
    out.red += c[i].red * f[i];
    out.green += c[i].green * f[i];
    out.blue += c[i].blue * f[i];
    out.filter += c[i].filter * f[i];
    out.transmit += c[i].transmit * f[i];
  }
  return out;
}

/// The palette index of the pixel pixel_at reads, or -1.
int index_at(const description::ImageMap& m, const ImageMapImage& img, double x, double y) {
  int ix, iy;
  pixel_of(m, img, x, y, ix, iy);
  return img.index(ix, iy);
}

/// Bilinear (2) and normalised-distance (4) interpolation between the four
/// pixels around the point (Interp, bilinear, norm_dist).
Color5 interpolate4(const description::ImageMap& m, const ImageMapImage& img, double x, double y, int& index) {
  x += 0.5;
  y += 0.5;
  const double ix = static_cast<int>(x), iy = static_cast<int>(y);
  const Color5 c[4] = {pixel_at(m, img, ix, iy), pixel_at(m, img, ix - 1, iy), pixel_at(m, img, ix, iy - 1),
                       pixel_at(m, img, ix - 1, iy - 1)};
  const int k[4] = {index_at(m, img, ix, iy), index_at(m, img, ix - 1, iy), index_at(m, img, ix, iy - 1),
                    index_at(m, img, ix - 1, iy - 1)};
  const double p = x - ix, q = y - iy;
  double f[4];
  if (m.interpolate == 4) {
    const double w[4] = {1.0 / ((1 - p) * (1 - p) + (1 - q) * (1 - q)), 1.0 / (p * p + (1 - q) * (1 - q)),
                         1.0 / ((1 - p) * (1 - p) + q * q), 1.0 / (p * p + q * q)};
    const double sum = w[0] + w[1] + w[2] + w[3];
    for (int i = 0; i < 4; ++i) f[i] = w[i] / sum;
  } else {
    f[0] = p * q;
    f[1] = (1 - p) * q;
    f[2] = p * (1 - q);
    f[3] = (1 - p) * (1 - q);
  }
  // Interp: the corners' indices weighed as the colours, truncated.
  double weighted_index = 0.0;
  for (int i = 0; i < 4; ++i) weighted_index += k[i] * f[i];
  index = static_cast<int>(weighted_index);
  return weighted(c, f);
}

/// Catmull-Rom weights of the four samples around x (cubic).
void cubic_weights(double x, double (&f)[4]) {
  const double p = x - static_cast<int>(x), q = 1 - p;
  f[0] = -0.5 * p * q * q;
  f[1] = 0.5 * q * (q * (3 * p + 1) + 1);
  f[2] = 0.5 * p * (p * (3 * q + 1) + 1);
  f[3] = -0.5 * q * p * p;
}

/// Bicubic interpolation (3) over the 4 x 4 pixels around the point
/// (InterpolateBicubic).
Color5 interpolate16(const description::ImageMap& m, const ImageMapImage& img, double x, double y) {
  x += 0.5;
  y += 0.5;
  const int ix = static_cast<int>(x), iy = static_cast<int>(y);
  double fx[4], fy[4];
  cubic_weights(x, fx);
  cubic_weights(y, fy);
  Color5 out{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const Color5 c = pixel_at(m, img, ix + i - 2, iy + j - 2);
      const double f = fx[i] * fy[j];
      out.red += c.red * f;
      out.green += c.green * f;
      out.blue += c.blue * f;
      out.filter += c.filter * f;
      out.transmit += c.transmit * f;
    }
  return out;
}

}  // namespace

ImageMapImage::ImageMapImage(int width, int height, std::vector<float> rgbft, std::vector<short> indices)
    : width_(width), height_(height), rgbft_(std::move(rgbft)), indices_(std::move(indices)) {}

std::vector<unsigned> png_palette(const std::string& file) {
  // PNG (ISO/IEC 15948): the signature, then chunks of a 4-byte big-endian
  // length, a 4-byte type, the data and a CRC. IHDR's colour type 3 is
  // indexed colour, PLTE holds the palette as RGB triples.
  std::ifstream in(file, std::ios::binary);
  unsigned char signature[8];
  static constexpr unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (!in.read(reinterpret_cast<char*>(signature), 8) || !std::equal(signature, signature + 8, kPng)) return {};
  bool indexed = false;
  for (;;) {
    unsigned char head[8];
    if (!in.read(reinterpret_cast<char*>(head), 8)) return {};
    const std::uint32_t length = std::uint32_t{head[0]} << 24 | std::uint32_t{head[1]} << 16 | std::uint32_t{head[2]} << 8 | head[3];
    const std::string type(reinterpret_cast<const char*>(head + 4), 4);
    if (length > (1u << 26)) return {};
    std::vector<unsigned char> data(length);
    if (!in.read(reinterpret_cast<char*>(data.data()), static_cast<std::streamsize>(length))) return {};
    in.ignore(4);  // CRC
    if (type == "IHDR" && length >= 10) indexed = data[9] == 3;
    if (type == "PLTE") {
      if (!indexed) return {};
      std::vector<unsigned> palette;
      for (std::size_t i = 0; i + 2 < data.size(); i += 3)
        palette.push_back(unsigned{data[i]} << 16 | unsigned{data[i + 1]} << 8 | data[i + 2]);
      return palette;
    }
    if (type == "IDAT" || type == "IEND") return {};
  }
}

Color5 ImageMapImage::pixel(int x, int y) const {
  const float* p = &rgbft_[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x)) * 5];
  return {p[0], p[1], p[2], p[3], p[4]};
}

std::shared_ptr<const ImageMapImage> ImageMapImage::load(const description::ImageMap& map,
                                                         const description::GlobalSettings& globals) {
  using Key = std::tuple<std::string, double, bool, double, bool, bool>;
  static std::mutex mutex;
  static std::map<Key, std::weak_ptr<const ImageMapImage>> cache;
  const Key key{map.file, map.gamma, globals.decode_image_gamma, globals.assumed_gamma, map.data, map.use_index};
  std::lock_guard<std::mutex> lock(mutex);
  if (auto found = cache[key].lock()) return found;

  FloatImage file;
  try {
    file = read_image_file(map.file);
  } catch (const KernelError& e) {
    throw KernelError(e.what(), map.where);
  }
  if (file.width <= 0 || file.height <= 0 || file.channels <= 0)
    throw KernelError("image '" + map.file + "' is empty", map.where);
  // POV-Ray 3.7 (Parse_Image, gamma mode 3.7): the file's curve (or the
  // `gamma` given) decodes to linear, assumed_gamma encodes to the
  // working space; older scenes take the stored values.
  const double file_gamma = map.gamma > 0.0 ? map.gamma : file.file_gamma;
  auto to_working = [&](double v) {
    if (map.data) {
      // A bump map's heights: as stored, or decoded to linear by the `gamma` given.
      return map.gamma <= 0.0 || map.gamma == 1.0 ? v : std::pow(std::max(v, 0.0), map.gamma);
    }
    if (!globals.decode_image_gamma) return v;
    const double linear = file_gamma <= 0.0 ? srgb_decode(v) : file_gamma == 1.0 ? v : std::pow(std::max(v, 0.0), file_gamma);
    return globals.assumed_gamma == 1.0 ? linear : std::pow(std::max(linear, 0.0), 1.0 / globals.assumed_gamma);
  };
  const int n = file.channels;
  const std::size_t count = static_cast<std::size_t>(file.width) * static_cast<std::size_t>(file.height);
  std::vector<float> rgbft(count * 5);
  // use_index: each pixel's palette entry, found again by its colour (the
  // image reader expands palettes; the first entry of a colour wins).
  std::vector<short> indices;
  if (map.use_index) {
    const std::vector<unsigned> palette = png_palette(map.file);
    if (!palette.empty() && n >= 3) {
      std::unordered_map<unsigned, short> entry;
      for (std::size_t k = palette.size(); k-- > 0;) entry[palette[k]] = static_cast<short>(k);
      indices.resize(count);
      auto byte = [](float v) { return static_cast<unsigned>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
      for (std::size_t i = 0; i < count; ++i) {
        const float* s = &file.pixels[i * static_cast<std::size_t>(n)];
        const auto found = entry.find(byte(s[0]) << 16 | byte(s[1]) << 8 | byte(s[2]));
        indices[i] = found == entry.end() ? short{0} : found->second;
      }
    }
  }
  for (std::size_t i = 0; i < count; ++i) {
    const float* s = &file.pixels[i * static_cast<std::size_t>(n)];
    // Grey (1), grey and alpha (2), colour (3), colour and alpha (4+).
    const double r = s[0], g = n >= 3 ? s[1] : s[0], b = n >= 3 ? s[2] : s[0];
    const double alpha = n == 2 ? s[1] : n >= 4 ? s[3] : 1.0;
    float* d = &rgbft[i * 5];
    d[0] = static_cast<float>(to_working(r));
    d[1] = static_cast<float>(to_working(g));
    d[2] = static_cast<float>(to_working(b));
    d[3] = 0.0f;
    d[4] = static_cast<float>(1.0 - alpha);
  }
  auto image = std::make_shared<const ImageMapImage>(file.width, file.height, std::move(rgbft), std::move(indices));
  cache[key] = image;
  return image;
}

bool image_map_position(const description::ImageMap& m, const ImageMapImage& img, const Vec3& p, double& x,
                        double& y) {
  const double w = img.width(), h = img.height();
  // The mappers scale by the repeated size; the offset, the once test and
  // the wrap work in the image's own pixels (imageutil.cpp's map_pos).
  if (!map_point(m, w * m.repeat.x, h * m.repeat.y, p, x, y)) return false;
  x += -m.offset.x * w + kEpsilon;
  y += -m.offset.y * h + kEpsilon;
  if (m.once && (x >= w || y >= h || x < 0.0 || y < 0.0)) return false;
  x = wrap(x, w);
  y = wrap(-y, h);  // image rows run from the top
  return true;
}

Color5 image_map_sample(const description::ImageMap& m, const ImageMapImage& img, double x, double y, int& index) {
  switch (m.interpolate) {
    case 2: case 4: return interpolate4(m, img, x, y, index);
    case 3: index = -1; return interpolate16(m, img, x, y);
    default: index = index_at(m, img, x, y); return pixel_at(m, img, x, y);
  }
}

Color5 image_map_color(const description::ImageMap& m, const ImageMapImage& img, const Vec3& p) {
  const Color5 clear{1.0, 1.0, 1.0, 0.0, 1.0};
  double x, y;
  if (!image_map_position(m, img, p, x, y)) return clear;
  int index;
  return image_map_sample(m, img, x, y, index);
}

}  // namespace vermeer
