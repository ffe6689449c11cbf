// LDR-FLIP, following the construction of Andersson et al. 2020 (HPG), §3–4:
// a colour pipeline (contrast-sensitivity filtering in an opponent space,
// then a Hunt-adjusted HyAB distance) and a feature pipeline (edges and
// points of the achromatic channel), combined per pixel as
// ΔE_c ^ (1 − ΔE_f).
#include "compare/flip.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace vermeer::compare {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// One image channel, row-major.
struct Plane {
  int width = 0, height = 0;
  std::vector<double> v;
  Plane(int w, int h) : width(w), height(h), v(static_cast<size_t>(w) * h) {}
  double& at(int x, int y) { return v[static_cast<size_t>(y) * width + x]; }
  double at(int x, int y) const { return v[static_cast<size_t>(y) * width + x]; }
};

using Kernel = std::vector<double>;  ///< odd length, centred

/// Separable 2-D convolution with the border pixels repeated outwards.
Plane convolve(const Plane& in, const Kernel& along_x, const Kernel& along_y) {
  const int rx = static_cast<int>(along_x.size() / 2), ry = static_cast<int>(along_y.size() / 2);
  Plane rows(in.width, in.height), out(in.width, in.height);
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < in.width; ++x) {
      double s = 0;
      for (int k = -rx; k <= rx; ++k) s += along_x[k + rx] * in.at(std::clamp(x + k, 0, in.width - 1), y);
      rows.at(x, y) = s;
    }
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < in.width; ++x) {
      double s = 0;
      for (int k = -ry; k <= ry; ++k) s += along_y[k + ry] * rows.at(x, std::clamp(y + k, 0, in.height - 1));
      out.at(x, y) = s;
    }
  return out;
}

// --- Colour spaces (sRGB primaries, D65 white) ---------------------------

using Vec3 = std::array<double, 3>;

constexpr Vec3 kD65 = {0.950428545, 1.0, 1.088900371};

double srgb_to_linear(double c) { return c > 0.04045 ? std::pow((c + 0.055) / 1.055, 2.4) : c / 12.92; }

Vec3 linear_rgb_to_xyz(const Vec3& c) {
  // IEC 61966-2-1's matrix in exact rational form.
  return {(10135552 * c[0] + 8788810 * c[1] + 4435075 * c[2]) / 24577794.0,
          (2613072 * c[0] + 8788810 * c[1] + 887015 * c[2]) / 12288897.0,
          (1425312 * c[0] + 8788810 * c[1] + 70074185 * c[2]) / 73733382.0};
}

Vec3 xyz_to_linear_rgb(const Vec3& c) {
  return {3.241003275 * c[0] - 1.537398934 * c[1] - 0.498615861 * c[2],
          -0.969224334 * c[0] + 1.875930071 * c[1] + 0.041554224 * c[2],
          0.055639423 * c[0] - 0.204011202 * c[1] + 1.057148933 * c[2]};
}

/// YCxCz (Zhang and Wandell's S-CIELAB opponent space): CIELAB without the
/// cube root, linear in XYZ so that filtering it is meaningful.
Vec3 xyz_to_ycxcz(const Vec3& c) {
  const double x = c[0] / kD65[0], y = c[1] / kD65[1], z = c[2] / kD65[2];
  return {116 * y - 16, 500 * (x - y), 200 * (y - z)};
}

Vec3 ycxcz_to_xyz(const Vec3& c) {
  const double y = (c[0] + 16) / 116;
  return {(y + c[1] / 500) * kD65[0], y * kD65[1], (y - c[2] / 200) * kD65[2]};
}

Vec3 xyz_to_lab(const Vec3& c) {
  constexpr double delta = 6.0 / 29.0;
  auto f = [&](double t) { return t > delta * delta * delta ? std::cbrt(t) : t / (3 * delta * delta) + 4.0 / 29.0; };
  const double fx = f(c[0] / kD65[0]), fy = f(c[1] / kD65[1]), fz = f(c[2] / kD65[2]);
  return {116 * fy - 16, 500 * (fx - fy), 200 * (fy - fz)};
}

/// The Hunt effect: chroma is perceived weaker at low luminance (§4.1).
Vec3 hunt_adjusted(const Vec3& lab) { return {lab[0], 0.01 * lab[0] * lab[1], 0.01 * lab[0] * lab[2]}; }

Vec3 perceptual_colour_of_linear_rgb(Vec3 rgb) {
  for (double& c : rgb) c = std::clamp(c, 0.0, 1.0);
  return hunt_adjusted(xyz_to_lab(linear_rgb_to_xyz(rgb)));
}

/// HyAB (Abasi, Tehran and Fairchild 2020): city-block in lightness,
/// Euclidean in the chroma plane — better than ΔE for large differences.
double hyab(const Vec3& a, const Vec3& b) { return std::abs(a[0] - b[0]) + std::hypot(a[1] - b[1], a[2] - b[2]); }

// --- Contrast sensitivity ------------------------------------------------

/// One opponent channel's CSF as a sum of two Gaussians in the spatial
/// domain, s(r) = Σ a_i √(π/b_i) exp(−π² r² / b_i), r in degrees (§3.1).
struct Csf {
  double a1, b1, a2, b2;
};
constexpr Csf kAchromatic{1.0, 0.0047, 0.0, 1e-5};
constexpr Csf kRedGreen{1.0, 0.0053, 0.0, 1e-5};
constexpr Csf kBlueYellow{34.1, 0.04, 13.5, 0.025};

/// The filter radius in pixels: three standard deviations of the widest
/// Gaussian of all three channels, so that all channels share one support.
int csf_radius(double ppd) {
  const double widest = std::max({kAchromatic.b1, kRedGreen.b1, kBlueYellow.b1, kBlueYellow.b2});
  return static_cast<int>(std::ceil(3 * std::sqrt(widest / (2 * kPi * kPi)) * ppd));
}

/// exp(−π² (x/ppd)² / b) for x in [−r, r]: one Gaussian factor, unnormalised.
Kernel gaussian_factor(double b, int radius, double ppd) {
  Kernel k(2 * radius + 1);
  for (int x = -radius; x <= radius; ++x) k[x + radius] = std::exp(-kPi * kPi * (x / ppd) * (x / ppd) / b);
  return k;
}

/// Filters a plane with the CSF; each Gaussian term is separable, and the
/// 2-D kernel's sum normalises the whole so that flat regions keep their value.
Plane csf_filter(const Plane& in, const Csf& csf, double ppd) {
  const int r = csf_radius(ppd);
  const Kernel g1 = gaussian_factor(csf.b1, r, ppd), g2 = gaussian_factor(csf.b2, r, ppd);
  const double w1 = csf.a1 * std::sqrt(kPi / csf.b1), w2 = csf.a2 * std::sqrt(kPi / csf.b2);
  const double s1 = std::accumulate(g1.begin(), g1.end(), 0.0), s2 = std::accumulate(g2.begin(), g2.end(), 0.0);
  const double total = w1 * s1 * s1 + w2 * s2 * s2;
  Plane out = convolve(in, g1, g1);
  for (double& v : out.v) v *= w1 / total;
  if (w2 != 0) {
    const Plane second = convolve(in, g2, g2);
    for (size_t i = 0; i < out.v.size(); ++i) out.v[i] += w2 / total * second.v[i];
  }
  return out;
}

// --- Features ------------------------------------------------------------

/// The first (edges) or second (points) derivative of a Gaussian whose
/// peak-to-trough width, 0.082°, matches human edge detection (§3.2). Its
/// positive and negative weights are each normalised to ±1.
struct FeatureKernels {
  Kernel derivative, smoothing;
};

FeatureKernels feature_kernels(double ppd, bool points) {
  const double sd = 0.5 * 0.082 * ppd;
  const int r = static_cast<int>(std::ceil(3 * sd));
  FeatureKernels k{Kernel(2 * r + 1), Kernel(2 * r + 1)};
  double positive = 0, negative = 0, smooth = 0;
  for (int x = -r; x <= r; ++x) {
    const double g = std::exp(-(x * x) / (2 * sd * sd));
    const double d = points ? (x * x / (sd * sd) - 1) * g : -x * g;
    k.derivative[x + r] = d;
    k.smoothing[x + r] = g;
    (d > 0 ? positive : negative) += std::abs(d);
    smooth += g;
  }
  for (double& d : k.derivative) d /= d > 0 ? positive : negative;
  for (double& g : k.smoothing) g /= smooth;
  return k;
}

/// |∇| of the feature filter's response, per pixel.
Plane feature_magnitude(const Plane& luminance, double ppd, bool points) {
  const FeatureKernels k = feature_kernels(ppd, points);
  const Plane along_x = convolve(luminance, k.derivative, k.smoothing);
  const Plane along_y = convolve(luminance, k.smoothing, k.derivative);
  Plane out(luminance.width, luminance.height);
  for (size_t i = 0; i < out.v.size(); ++i) out.v[i] = std::hypot(along_x.v[i], along_y.v[i]);
  return out;
}

// --- The pipeline --------------------------------------------------------

struct Opponent {
  Plane y, cx, cz;
};

Opponent to_opponent(const RgbImage& image) {
  Opponent o{Plane(image.width, image.height), Plane(image.width, image.height), Plane(image.width, image.height)};
  for (int py = 0; py < image.height; ++py)
    for (int px = 0; px < image.width; ++px) {
      const Vec3 rgb = {srgb_to_linear(image.at(px, py, 0)), srgb_to_linear(image.at(px, py, 1)),
                        srgb_to_linear(image.at(px, py, 2))};
      const Vec3 c = xyz_to_ycxcz(linear_rgb_to_xyz(rgb));
      o.y.at(px, py) = c[0];
      o.cx.at(px, py) = c[1];
      o.cz.at(px, py) = c[2];
    }
  return o;
}

/// The image as a viewer at `ppd` perceives its colours: CSF-filtered, back
/// to linear RGB (clamped to the displayable cube), Hunt-adjusted L*a*b*.
std::vector<Vec3> perceived_colours(const Opponent& o, double ppd) {
  const Plane y = csf_filter(o.y, kAchromatic, ppd), cx = csf_filter(o.cx, kRedGreen, ppd),
              cz = csf_filter(o.cz, kBlueYellow, ppd);
  std::vector<Vec3> out(y.v.size());
  for (size_t i = 0; i < out.size(); ++i)
    out[i] = perceptual_colour_of_linear_rgb(xyz_to_linear_rgb(ycxcz_to_xyz({y.v[i], cx.v[i], cz.v[i]})));
  return out;
}

/// Maps the exponentiated HyAB distance into [0, 1]: the first 40 % of the
/// largest distance (green to blue) onto [0, 0.95], the rest compressed
/// into the last 5 % (§4.1).
double redistribute(double distance, double largest) {
  constexpr double pc = 0.4, pt = 0.95;
  const double knee = pc * largest;
  return distance < knee ? pt / knee * distance : pt + (distance - knee) / (largest - knee) * (1 - pt);
}

Plane normalised_luminance(const Opponent& o) {
  Plane y = o.y;
  for (double& v : y.v) v = (v + 16) / 116;
  return y;
}

}  // namespace

double FlipMap::mean() const {
  if (values.empty()) return 0;
  double s = 0;
  for (float v : values) s += v;
  return s / static_cast<double>(values.size());
}

FlipMap flip(const RgbImage& reference, const RgbImage& test, double ppd) {
  if (reference.width != test.width || reference.height != test.height)
    throw std::invalid_argument("the images differ in size");
  constexpr double qc = 0.7, qf = 0.5;  // colour and feature exponents (§4)

  const Opponent ref = to_opponent(reference), tst = to_opponent(test);
  const std::vector<Vec3> ref_colour = perceived_colours(ref, ppd), tst_colour = perceived_colours(tst, ppd);
  const double largest =
      std::pow(hyab(perceptual_colour_of_linear_rgb({0, 1, 0}), perceptual_colour_of_linear_rgb({0, 0, 1})), qc);

  const Plane ref_y = normalised_luminance(ref), tst_y = normalised_luminance(tst);
  const Plane ref_edges = feature_magnitude(ref_y, ppd, false), tst_edges = feature_magnitude(tst_y, ppd, false);
  const Plane ref_points = feature_magnitude(ref_y, ppd, true), tst_points = feature_magnitude(tst_y, ppd, true);

  FlipMap map{reference.width, reference.height, std::vector<float>(ref_colour.size())};
  for (size_t i = 0; i < map.values.size(); ++i) {
    const double colour = redistribute(std::pow(hyab(ref_colour[i], tst_colour[i]), qc), largest);
    const double feature_difference =
        std::max(std::abs(ref_edges.v[i] - tst_edges.v[i]), std::abs(ref_points.v[i] - tst_points.v[i]));
    const double feature = std::pow(feature_difference / std::sqrt(2.0), qf);
    map.values[i] = static_cast<float>(std::clamp(std::pow(colour, 1 - feature), 0.0, 1.0));
  }
  return map;
}

RgbImage flip_heat_map(const FlipMap& map) {
  // Piecewise-linear through black, deep purple, red, orange, pale yellow:
  // lightness rises monotonically, so the order of errors reads at a glance.
  static constexpr std::array<Vec3, 5> stops = {
      Vec3{0.0, 0.0, 0.02}, Vec3{0.32, 0.07, 0.45}, Vec3{0.78, 0.18, 0.36}, Vec3{0.99, 0.55, 0.24}, Vec3{0.99, 0.99, 0.75}};
  RgbImage out{map.width, map.height, std::vector<float>(map.values.size() * 3)};
  for (size_t i = 0; i < map.values.size(); ++i) {
    const double t = std::clamp<double>(map.values[i], 0.0, 1.0) * (stops.size() - 1);
    const size_t k = std::min<size_t>(static_cast<size_t>(t), stops.size() - 2);
    const double f = t - k;
    for (int c = 0; c < 3; ++c) out.values[i * 3 + c] = static_cast<float>(stops[k][c] * (1 - f) + stops[k + 1][c] * f);
  }
  return out;
}

}  // namespace vermeer::compare
