// libpng's full API rather than its simplified png_image_write: the
// simplified one takes 16-bit samples as linear light and would mark such a
// file gAMA 1.0, where ours are sRGB- or gamma-encoded like the 8-bit ones.
#include "png_writer.hpp"

#include "file_extension.hpp"

#include <png.h>

#include <bit>
#include <csetjmp>
#include <cstdio>
#include <cerrno>
#include <cstring>
#include <string>
#include <vector>

namespace vermeer {
namespace {

/// libpng reports errors by calling this and then longjmp-ing back to the
/// setjmp in write_rows: the message is kept in the struct's error pointer.
void record_error(png_structp png, png_const_charp message) {
  auto* out = static_cast<char*>(png_get_error_ptr(png));
  std::snprintf(out, 256, "%s", message);
  png_longjmp(png, 1);
}
void ignore_warning(png_structp, png_const_charp) {}

int color_type_of(int channels) {
  switch (channels) {
    case 1: return PNG_COLOR_TYPE_GRAY;
    case 2: return PNG_COLOR_TYPE_GRAY_ALPHA;
    case 4: return PNG_COLOR_TYPE_RGB_ALPHA;
    default: return PNG_COLOR_TYPE_RGB;
  }
}

/// Everything between setjmp and the longjmp that may come back to it is
/// plain C data: no destructor is skipped by libpng's error return.
bool write_rows(std::FILE* file, const PngPixels& p, png_bytep* rows, PngTransfer transfer, double gamma, char* error) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, error, record_error, ignore_warning);
  if (!png) {
    std::snprintf(error, 256, "libpng could not start");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    if (!info) std::snprintf(error, 256, "libpng could not start");
    png_destroy_write_struct(&png, info ? &info : nullptr);
    return false;
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, static_cast<png_uint_32>(p.width), static_cast<png_uint_32>(p.height), p.bits,
               color_type_of(p.channels), PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (transfer == PngTransfer::srgb)
    png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
  else if (transfer == PngTransfer::power && gamma > 0.0)
    png_set_gAMA(png, info, 1.0 / gamma);
  png_write_info(png, info);
  // PNG stores 16-bit samples most significant byte first.
  if (p.bits == 16 && std::endian::native == std::endian::little) png_set_swap(png);
  png_write_image(png, rows);
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

bool is_png_path(const std::filesystem::path& path) {
  return lowercase_extension(path) == ".png";
}

std::string write_png(const std::filesystem::path& path, const PngPixels& p, PngTransfer transfer, double gamma) {
  if (p.width <= 0 || p.height <= 0 || p.channels < 1 || p.channels > 4 || (p.bits != 8 && p.bits != 16) || !p.samples)
    return "not an image PNG can hold";
  const size_t row_bytes = static_cast<size_t>(p.width) * static_cast<size_t>(p.channels) * static_cast<size_t>(p.bits / 8);
  std::vector<png_bytep> rows(static_cast<size_t>(p.height));
  auto* base = static_cast<png_bytep>(const_cast<void*>(p.samples));  // libpng's row type is not const
  for (size_t y = 0; y < rows.size(); ++y) rows[y] = base + y * row_bytes;

  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (!file) return std::strerror(errno);
  char error[256] = "";
  const bool wrote = write_rows(file, p, rows.data(), transfer, gamma, error);
  const bool flushed = std::fflush(file) == 0;
  const int flush_errno = errno;
  const bool closed = std::fclose(file) == 0;
  if (!wrote) return error;
  if (!flushed || !closed) return std::strerror(flushed ? errno : flush_errno);
  return {};
}

}  // namespace vermeer
