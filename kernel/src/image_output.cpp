// Image output with POV-Ray 3.7's gamma rule (gamma.hpp): PNG through
// libpng (png_writer.hpp says why), every other format through the
// image-file module (OpenImageIO; image_io.cpp). The file is written beside its destination under a
// temporary name and renamed over it only when complete, so an existing
// image survives any failure (DESIGN-NOTES 8).
#include <vermeer/kernel/error.hpp>
#include <vermeer/kernel/image_io.hpp>
#include <vermeer/kernel/image_output.hpp>
#include <vermeer/kernel/large_buffer.hpp>

#include "file_extension.hpp"
#include "gamma.hpp"
#include "image_io_module.hpp"
#include "png_writer.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <string>
#include <system_error>
#include <unistd.h>
#include <vector>

namespace vermeer {
namespace {

bool is_float_format(const std::filesystem::path& path) {
  const std::string ext = lowercase_extension(path);
  return ext == ".exr" || ext == ".hdr" || ext == ".pfm";
}

std::filesystem::path temporary_beside(const std::filesystem::path& path) {
  // Appended piecewise: GCC 12 warns falsely (-Wrestrict) on "." + string.
  std::string name(1, '.');
  name.append(path.filename().string());
  name.append(".vermeer-");
  name.append(std::to_string(::getpid()));
  name.append(".tmp");
  std::filesystem::path tmp = path;
  tmp.replace_filename(name);
  return tmp;
}

void remove_quietly(const std::filesystem::path& path) {
  std::error_code ignored;
  std::filesystem::remove(path, ignored);
}

/// A film value as the file's channel value before quantisation.
double file_value(double value, bool float_file, const OutputOptions& options) {
  if (!options.gamma_correction) return value;
  const double linear = gamma::decode_working(value, options.assumed_gamma);
  return float_file ? linear : gamma::encode_file(linear, options.file_gamma);
}

}  // namespace

void prepare_image_output(const std::filesystem::path& path) {
  if (!is_png_path(path)) preload_image_io();
}

double encode_channel(double value, const OutputOptions& options) {
  return static_cast<double>(gamma::quantize(file_value(value, false, options), 255));
}

void write_image(const Film& film, const std::filesystem::path& path, const OutputOptions& options) {
  if (film.width() <= 0 || film.height() <= 0) throw KernelError("cannot write an empty image to " + path.string());
  if (options.bits_per_channel != 8 && options.bits_per_channel != 16)
    throw KernelError("bits per channel must be 8 or 16, not " + std::to_string(options.bits_per_channel));

  const bool linear_file = is_float_format(path);
  const int channels = options.alpha ? 4 : 3;
  const int w = film.width(), h = film.height();
  const bool srgb = !linear_file && options.gamma_correction && options.file_gamma <= 0.0;

  const unsigned max_value = options.bits_per_channel == 16 ? 65535u : 255u;
  const size_t count = static_cast<size_t>(w) * static_cast<size_t>(h) * static_cast<size_t>(channels);
  // The samples go straight into the buffer of the file's type, in huge
  // pages (a 1920 x 1440 image is 8-33 MB), converted row by row on the
  // render threads: the gamma curve is two pow calls per channel. Each row
  // is converted alone, so the bytes do not depend on the thread count.
  LargeBuffer<float> fpixels;
  LargeBuffer<uint16_t> wide;
  LargeBuffer<uint8_t> bytes;
  if (linear_file) fpixels.resize(count);
  else if (max_value == 255u) bytes.resize(count);
  else wide.resize(count);

  auto convert_row = [&](int y) {
    for (int x = 0; x < w; ++x) {
      const double a = options.alpha ? std::clamp(film.alpha(x, y), 0.0, 1.0) : 1.0;
      // The film's colour is premultiplied by coverage under +UA. Integer
      // files store it apart from alpha, divided in linear light before
      // the transfer curve, as POV-Ray 3.7 writes them; floating-point
      // ones (EXR) keep it premultiplied, their convention.
      const Rgb c = options.alpha && !linear_file && a > 0.0 ? film.mean(x, y) / a : film.mean(x, y);
      const size_t base = (static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x)) *
                          static_cast<size_t>(channels);
      auto store = [&](size_t i, double v) {
        if (linear_file) fpixels[i] = static_cast<float>(v);
        else if (max_value == 255u) bytes[i] = static_cast<uint8_t>(gamma::quantize(v, max_value));
        else wide[i] = static_cast<uint16_t>(gamma::quantize(v, max_value));
      };
      for (int k = 0; k < 3; ++k) store(base + static_cast<size_t>(k), file_value(c[k], linear_file, options));
      if (options.alpha) store(base + 3, a);
    }
  };
  auto convert = [&] {
    tbb::parallel_for(tbb::blocked_range<int>(0, h), [&](const tbb::blocked_range<int>& rows) {
      for (int y = rows.begin(); y != rows.end(); ++y) convert_row(y);
    });
  };
  if (options.threads > 0) tbb::task_arena(options.threads).execute(convert);
  else convert();

  const bool png = is_png_path(path);
  const void* data = nullptr;
  int data_type = VM_IMAGE_UINT8;
  if (linear_file) {
    data = fpixels.data();
    data_type = VM_IMAGE_FLOAT;
  } else if (max_value == 255u) {
    data = bytes.data();
  } else {
    data = wide.data();
    data_type = VM_IMAGE_UINT16;
  }

  // The format follows the destination's extension, not the temporary name.
  const std::filesystem::path tmp = temporary_beside(path);
  std::string error;
  if (png) {
    const PngTransfer transfer = srgb ? PngTransfer::srgb
                                 : options.gamma_correction ? PngTransfer::power
                                                            : PngTransfer::unstated;
    error = write_png(tmp, PngPixels{w, h, channels, max_value == 255u ? 8 : 16, data}, transfer, options.file_gamma);
  } else {
    const vm_image_write_request request{tmp.c_str(), path.c_str(), w, h, channels, options.alpha ? 3 : -1,
                                         data_type, data, srgb ? 1 : 0, linear_file ? 0 : 1};
    char message[1024] = "";
    if (!image_io_module().write(&request, message, sizeof message)) error = message;
  }
  if (!error.empty()) {
    remove_quietly(tmp);
    throw KernelError("cannot write " + path.string() + ": " + error);
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    remove_quietly(tmp);
    throw KernelError("cannot write " + path.string() + ": " + ec.message());
  }
}

}  // namespace vermeer
