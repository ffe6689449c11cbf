// The checkpoint file: a header, the finished-unit flags, then the exact
// accumulators of every finished unit's pixels, and a checksum of it all
// so a truncated or damaged file is refused rather than half-used. The
// numbers are written in the machine's own byte order (a checkpoint
// continues a render on the machine, or the same kind of machine, that
// started it); the header's byte-order mark refuses any other.
#include <vermeer/kernel/error.hpp>
#include <vermeer/kernel/render_checkpoint.hpp>

#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>

namespace vermeer {
namespace {

constexpr std::string_view kMagic = "vermeer checkpoint\n";
constexpr uint32_t kVersion = 1;
constexpr uint32_t kByteOrderMark = 0x01020304u;

/// FNV-1a, 64 bits: enough to notice truncation and damage.
uint64_t fnv1a(const std::string& bytes) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}

class Writer {
 public:
  template <class T>
  void put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes_.append(reinterpret_cast<const char*>(&value), sizeof value);
  }
  void put_bytes(const void* data, size_t size) { bytes_.append(static_cast<const char*>(data), size); }
  std::string& bytes() { return bytes_; }

 private:
  std::string bytes_;
};

class Reader {
 public:
  Reader(const std::string& bytes, const std::string& what) : bytes_(bytes), what_(what) {}
  template <class T>
  T get() {
    T value;
    get_bytes(&value, sizeof value);
    return value;
  }
  void get_bytes(void* out, size_t size) {
    if (bytes_.size() - offset_ < size) fail("it is truncated");
    std::memcpy(out, bytes_.data() + offset_, size);
    offset_ += size;
  }
  [[noreturn]] void fail(const std::string& why) const {
    throw KernelError(what_ + ": " + why);
  }

 private:
  const std::string& bytes_;
  const std::string& what_;
  size_t offset_ = 0;
};

void put_accumulator(Writer& w, const Film::Accumulator& a) {
  const double values[7] = {a.sum.x, a.sum.y, a.sum.z, a.sum_squares.x, a.sum_squares.y, a.sum_squares.z, a.alpha_sum};
  w.put_bytes(values, sizeof values);
  w.put(a.count);
}

Film::Accumulator get_accumulator(Reader& r) {
  double v[7];
  r.get_bytes(v, sizeof v);
  Film::Accumulator a;
  a.sum = Rgb{v[0], v[1], v[2]};
  a.sum_squares = Rgb{v[3], v[4], v[5]};
  a.alpha_sum = v[6];
  a.count = r.get<uint32_t>();
  return a;
}

}  // namespace

int RenderCheckpoint::finished_count() const {
  int n = 0;
  for (uint8_t f : finished) n += f ? 1 : 0;
  return n;
}

PixelRect RenderCheckpoint::unit_rect(int u) const {
  const int x0 = (u % units_x) * unit_size, y0 = (u / units_x) * unit_size;
  return PixelRect{x0, y0, x0 + unit_size, y0 + unit_size}.intersect(PixelRect{0, 0, film.width(), film.height()});
}

std::string checkpoint_bytes(const RenderCheckpoint& checkpoint, uint64_t fingerprint) {
  Writer w;
  w.put_bytes(kMagic.data(), kMagic.size());
  w.put(kByteOrderMark);
  w.put(kVersion);
  w.put(fingerprint);
  const int32_t header[5] = {checkpoint.film.width(), checkpoint.film.height(), checkpoint.unit_size,
                             checkpoint.units_x, checkpoint.units_y};
  w.put_bytes(header, sizeof header);
  w.put(static_cast<uint8_t>(checkpoint.resumable));
  w.put_bytes(checkpoint.finished.data(), checkpoint.finished.size());
  for (int u = 0; u < checkpoint.unit_count(); ++u) {
    if (!checkpoint.finished[static_cast<size_t>(u)]) continue;
    const PixelRect r = checkpoint.unit_rect(u);
    for (int y = r.y0; y < r.y1; ++y)
      for (int x = r.x0; x < r.x1; ++x) put_accumulator(w, checkpoint.film.accumulator(x, y));
  }
  w.put(fnv1a(w.bytes()));
  return std::move(w.bytes());
}

void write_checkpoint(const RenderCheckpoint& checkpoint, uint64_t fingerprint, const std::filesystem::path& path) {
  const std::string bytes = checkpoint_bytes(checkpoint, fingerprint);
  const std::filesystem::path temporary = path.string() + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(temporary, ignored);
      throw KernelError("cannot write the render state '" + path.string() + "'");
    }
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) {
    std::filesystem::remove(temporary, error);
    throw KernelError("cannot write the render state '" + path.string() + "'");
  }
}

RenderCheckpoint read_checkpoint(const std::filesystem::path& path, uint64_t fingerprint) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw KernelError("cannot resume: there is no render state '" + path.string() + "'");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return checkpoint_from_bytes(bytes, fingerprint, "cannot resume from '" + path.string() + "'");
}

RenderCheckpoint checkpoint_from_bytes(const std::string& bytes, uint64_t fingerprint, const std::string& what) {
  Reader r(bytes, what);
  if (bytes.size() < kMagic.size() + sizeof(uint64_t) || bytes.compare(0, kMagic.size(), kMagic) != 0)
    r.fail("it is not a vermeer render state");
  uint64_t stored_sum = 0;
  std::memcpy(&stored_sum, bytes.data() + bytes.size() - sizeof stored_sum, sizeof stored_sum);
  if (fnv1a(bytes.substr(0, bytes.size() - sizeof stored_sum)) != stored_sum) r.fail("it is damaged or truncated");

  std::string magic(kMagic.size(), '\0');
  r.get_bytes(magic.data(), magic.size());
  if (r.get<uint32_t>() != kByteOrderMark) r.fail("it was written on a machine of another byte order");
  if (r.get<uint32_t>() != kVersion) r.fail("it was written by another version of vermeer");
  if (r.get<uint64_t>() != fingerprint)
    r.fail("it belongs to another scene or other settings (the scene, its include files, the image size or the "
           "sampling switches changed)");
  int32_t header[5];
  r.get_bytes(header, sizeof header);
  const auto [width, height, unit_size, units_x, units_y] = header;
  if (width <= 0 || height <= 0 || unit_size <= 0 || units_x != (width + unit_size - 1) / unit_size ||
      units_y != (height + unit_size - 1) / unit_size)
    r.fail("its image layout is inconsistent");

  RenderCheckpoint checkpoint;
  checkpoint.film = Film(width, height);
  checkpoint.unit_size = unit_size;
  checkpoint.units_x = units_x;
  checkpoint.units_y = units_y;
  checkpoint.resumable = r.get<uint8_t>() != 0;
  checkpoint.finished.resize(static_cast<size_t>(units_x) * static_cast<size_t>(units_y));
  r.get_bytes(checkpoint.finished.data(), checkpoint.finished.size());
  for (int u = 0; u < checkpoint.unit_count(); ++u) {
    if (!checkpoint.finished[static_cast<size_t>(u)]) continue;
    const PixelRect rect = checkpoint.unit_rect(u);
    for (int y = rect.y0; y < rect.y1; ++y)
      for (int x = rect.x0; x < rect.x1; ++x) checkpoint.film.accumulator(x, y) = get_accumulator(r);
  }
  if (r.get<uint64_t>() != stored_sum) r.fail("it is damaged or truncated");
  return checkpoint;
}

void merge_checkpoint(RenderCheckpoint& into, const RenderCheckpoint& from) {
  if (into.film.width() != from.film.width() || into.film.height() != from.film.height() ||
      into.unit_size != from.unit_size)
    throw KernelError("render states of different images cannot be merged");
  for (int u = 0; u < from.unit_count(); ++u) {
    if (!from.finished[static_cast<size_t>(u)]) continue;
    const PixelRect rect = from.unit_rect(u);
    for (int y = rect.y0; y < rect.y1; ++y)
      for (int x = rect.x0; x < rect.x1; ++x) into.film.accumulator(x, y) = from.film.accumulator(x, y);
    into.finished[static_cast<size_t>(u)] = 1;
  }
}

namespace {
constexpr uint32_t kUnitMark = 0x756e6974u;  // "unit"
}  // namespace

std::string unit_bytes(const RenderCheckpoint& checkpoint, int unit) {
  Writer w;
  w.put(kUnitMark);
  const int32_t header[4] = {unit, checkpoint.film.width(), checkpoint.film.height(), checkpoint.unit_size};
  w.put_bytes(header, sizeof header);
  const PixelRect r = checkpoint.unit_rect(unit);
  for (int y = r.y0; y < r.y1; ++y)
    for (int x = r.x0; x < r.x1; ++x) put_accumulator(w, checkpoint.film.accumulator(x, y));
  return std::move(w.bytes());
}

void merge_unit_bytes(RenderCheckpoint& into, const std::string& bytes, const std::string& what) {
  Reader r(bytes, what);
  if (r.get<uint32_t>() != kUnitMark) r.fail("it is not a finished unit");
  int32_t header[4];
  r.get_bytes(header, sizeof header);
  const auto [unit, width, height, unit_size] = header;
  if (width <= 0 || height <= 0 || unit_size <= 0) r.fail("its image layout is inconsistent");
  if (into.film.width() == 0) {
    into.film = Film(width, height);
    into.unit_size = unit_size;
    into.units_x = (width + unit_size - 1) / unit_size;
    into.units_y = (height + unit_size - 1) / unit_size;
    into.finished.assign(static_cast<size_t>(into.unit_count()), 0);
  }
  if (width != into.film.width() || height != into.film.height() || unit_size != into.unit_size || unit < 0 ||
      unit >= into.unit_count())
    r.fail("it is a unit of another image");
  const PixelRect rect = into.unit_rect(unit);
  for (int y = rect.y0; y < rect.y1; ++y)
    for (int x = rect.x0; x < rect.x1; ++x) into.film.accumulator(x, y) = get_accumulator(r);
  into.finished[static_cast<size_t>(unit)] = 1;
}

}  // namespace vermeer
