#include "render_state.hpp"

#include <bit>
#include <cstring>

namespace vermeer::cli {
namespace {

/// FNV-1a over the bytes of each value, in order.
class Fingerprint {
 public:
  template <class T>
  Fingerprint& add(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    unsigned char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    for (unsigned char c : bytes) mix(c);
    return *this;
  }
  Fingerprint& add(const std::string& text) {
    add(text.size());
    for (unsigned char c : text) mix(c);
    return *this;
  }
  std::uint64_t value() const { return h_; }

 private:
  void mix(unsigned char c) {
    h_ ^= c;
    h_ *= 0x100000001b3ull;
  }
  std::uint64_t h_ = 0xcbf29ce484222325ull;
};

}  // namespace

std::filesystem::path state_path(const std::filesystem::path& image) { return image.string() + ".state"; }

std::uint64_t render_fingerprint(std::uint64_t source_digest, const RenderOptions& o, double clock,
                                 const std::vector<std::pair<std::string, double>>& declares) {
  Fingerprint f;
  f.add(std::string("vermeer render state 1")).add(source_digest).add(clock);
  f.add(declares.size());
  for (const auto& [name, value] : declares) f.add(name).add(value);
  f.add(o.width).add(o.height).add(o.tile_size).add(o.antialias).add(o.antialias_threshold).add(o.antialias_depth);
  f.add(o.antialias_jitter).add(o.antialias_method).add(o.samples_per_pixel).add(o.target_error);
  f.add(o.max_samples_per_pixel).add(o.seed);
  const PixelRect region = o.region.value_or(PixelRect{0, 0, o.width, o.height});
  f.add(region.x0).add(region.y0).add(region.x1).add(region.y1);
  return f.value();
}

Film partial_image(const RenderCheckpoint& checkpoint, const PixelRect& region) {
  Film film = checkpoint.film;
  constexpr int kSquare = 8;
  for (int u = 0; u < checkpoint.unit_count(); ++u) {
    if (checkpoint.finished[static_cast<size_t>(u)]) continue;
    const PixelRect r = checkpoint.unit_rect(u).intersect(region);
    for (int y = r.y0; y < r.y1; ++y)
      for (int x = r.x0; x < r.x1; ++x) {
        film.accumulator(x, y) = Film::Accumulator{};
        const bool dark = ((x / kSquare) + (y / kSquare)) % 2 == 0;
        film.add_sample(x, y, Rgb{dark ? 0.02 : 0.08}, 0.0);
      }
  }
  return film;
}

}  // namespace vermeer::cli
