#include "pigment.hpp"

#include "function_binding.hpp"
#include "image_map.hpp"

#include <cmath>

namespace vermeer {
namespace {

/// POV-Ray's cycloidal(): a sine of the fractional part, one period per unit.
double cycloidal(double v) {
  if (v >= 0.0) return std::sin((v - std::floor(v)) * 2.0 * kPi);
  return -std::sin((-(v + std::floor(-v))) * 2.0 * kPi);
}

/// POV-Ray's Triangle_Wave(): 0 -> 1 -> 0 over each unit.
double triangle_wave(double v) {
  const double offset = v >= 0.0 ? v - std::floor(v) : v + 1.0 + std::floor(std::abs(v));
  return offset >= 0.5 ? 2.0 * (1.0 - offset) : 2.0 * offset;
}

}  // namespace

double shaped_pattern_value(const description::Pigment& pigment, const Vec3& p) {
  return shaped_warped_value(pigment, warp_pattern_point(pigment, p));
}

double shaped_warped_value(const description::Pigment& pigment, const Vec3& p) {
  double value = warped_pattern_value(pigment, p);
  // Evaluate_TPat: frequency and phase wrap the value with a modulus just
  // above 1 (POV-Ray's 1.00001), so that 1 itself survives.
  if (pigment.frequency != 0.0) value = std::fmod(value * pigment.frequency + pigment.phase, 1.00001);
  if (value < 0.0) value -= std::floor(value);  // negative frequencies
  switch (pigment.wave) {
    case description::WaveType::Ramp: break;
    case description::WaveType::Sine: value = (1.0 + cycloidal(value)) * 0.5; break;
    case description::WaveType::Triangle: value = triangle_wave(value); break;
    case description::WaveType::Scallop: value = std::abs(cycloidal(value * 0.5)); break;
    case description::WaveType::Cubic: value = value * value * (-2.0 * value + 3.0); break;
    case description::WaveType::Poly: value = std::pow(value, pigment.wave_exponent); break;
  }
  return value;
}

Color5 color_map_at(const std::vector<description::ColorMapEntry>& map, double value) {
  if (map.empty()) return {};
  // Search_Blend_Map: the first entry not below the value, and the one
  // before it; at or above the last entry, the last.
  std::size_t cur = map.size() - 1, prev = cur;
  if (value < map.back().value) {
    cur = 0;
    prev = 0;
    while (value > map[cur].value) prev = cur++;
  }
  if (value == map[cur].value) prev = cur;
  if (prev == cur) return map[cur].color;
  const Color5& a = map[prev].color;
  const Color5& b = map[cur].color;
  const double f = (value - map[prev].value) / (map[cur].value - map[prev].value);
  return {a.red + f * (b.red - a.red), a.green + f * (b.green - a.green), a.blue + f * (b.blue - a.blue),
          a.filter + f * (b.filter - a.filter), a.transmit + f * (b.transmit - a.transmit)};
}

PatternedPigment::PatternedPigment(const description::Pigment& p) : pigment(p) {
  if (pigment.color_map.empty()) pigment.color_map = description::default_color_map(pigment);
  object_to_pattern = glm::inverse(pigment.transform);
}

Color5 PatternedPigment::at(const Vec3& object_point, const Vec2& uv) const {
  const Vec3 p = pattern_point(object_point, uv);
  if (pigment.pattern == description::Pattern::ImageMap) {
    // Compute_Pigment's BITMAP_PATTERN: the image's colour at the warped point.
    if (!image) return {};
    return image_map_color(pigment.image, *image, warp_pattern_point(pigment, p));
  }
  if (!map.empty()) {
    // A pigment map (Compute_Pigment, Do_Average_Pigments): the entries
    // either side of the value, or for average all of them by weight, each
    // read at this pattern's warped point.
    const Vec3 w = warp_pattern_point(pigment, p);
    auto blend = [](Color5 a, const Color5& b, double f) {
      return Color5{a.red + f * b.red, a.green + f * b.green, a.blue + f * b.blue, a.filter + f * b.filter,
                    a.transmit + f * b.transmit};
    };
    if (pigment.pattern == description::Pattern::Average) {
      Color5 sum{};
      double total = 0.0;
      for (const auto& e : map) {
        sum = blend(sum, e.pigment->at(w, uv), e.value);
        total += e.value;
      }
      return total != 0.0 ? blend(Color5{}, sum, 1.0 / total) : sum;
    }
    const double value = shaped_warped_value(pigment, w);
    std::size_t cur = map.size() - 1, prev = cur;
    if (value < map.back().value) {
      cur = prev = 0;
      while (value > map[cur].value) prev = cur++;
    }
    if (value == map[cur].value) prev = cur;
    const Color5 upper = map[cur].pigment->at(w, uv);
    if (prev == cur) return upper;
    const double f = (value - map[prev].value) / (map[cur].value - map[prev].value);
    return blend(blend(Color5{}, map[prev].pigment->at(w, uv), 1.0 - f), upper, f);
  }
  return color_map_at(pigment.color_map, shaped_pattern_value(pigment, p));
}

CompiledPigment compile_pigment(const description::Pigment& pigment, const description::GlobalSettings& globals) {
  CompiledPigment c;
  c.color = pigment.color;
  if (pigment.patterned()) {
    c.pattern.emplace(pigment);
    if (c.pattern->pigment.noise_generator == 0) c.pattern->pigment.noise_generator = globals.noise_generator;
    c.pattern->pigment.number_of_waves = globals.number_of_waves;
    c.pattern->pigment.function = bind_function(pigment.function, globals);
    if (pigment.pattern == description::Pattern::ImageMap) c.pattern->image = ImageMapImage::load(pigment.image, globals);
    for (const auto& e : pigment.pigment_map)
      c.pattern->map.push_back({e.value, std::make_shared<const CompiledPigment>(compile_pigment(e.pigment, globals))});
  }
  c.transparent = c.pattern ? c.pattern->pigment.transparent() : pigment.transparent();
  if (c.pattern && c.pattern->image) {
    // An image map is transparent where its pixels are, or outside a once image.
    const auto& im = pigment.image;
    c.transparent = im.once || im.filter_all != 0.0 || im.transmit_all != 0.0;
    for (int y = 0; y < c.pattern->image->height() && !c.transparent; ++y)
      for (int x = 0; x < c.pattern->image->width() && !c.transparent; ++x)
        c.transparent = c.pattern->image->pixel(x, y).transmit != 0.0;
  }
  return c;
}

}  // namespace vermeer
