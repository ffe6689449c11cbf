// The image-file module: reading and writing through OpenImageIO, behind
// the C boundary of image_io_abi.h.
#include "image_io_abi.h"

#include <OpenImageIO/imageio.h>
#include <png.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace {

int fail(char* error, size_t size, const std::string& why) {
  std::snprintf(error, size, "%s", why.c_str());
  return 0;
}

OIIO::TypeDesc type_of(int type) {
  switch (type) {
    case VM_IMAGE_UINT16: return OIIO::TypeDesc::UINT16;
    case VM_IMAGE_FLOAT: return OIIO::TypeDesc::FLOAT;
    default: return OIIO::TypeDesc::UINT8;
  }
}

/// A palette PNG's indices, one byte per pixel, or nullptr when the file
/// is not a palette PNG. OpenImageIO expands a palette to its colours, but
/// POV-Ray's height fields take the index as the height ("Height Field":
/// "the palette index is used"), so those files are read once more with
/// libpng, which OpenImageIO uses for PNG itself.
unsigned char* palette_indices(const char* path, int width, int height) {
  std::FILE* file = std::fopen(path, "rb");
  if (!file) return nullptr;
  unsigned char signature[8];
  if (std::fread(signature, 1, 8, file) != 8 || png_sig_cmp(signature, 0, 8) != 0) {
    std::fclose(file);
    return nullptr;
  }
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  unsigned char* volatile indices = nullptr;
  png_bytep* volatile rows = nullptr;
  if (!png || !info || setjmp(png_jmpbuf(png))) {
    // libpng reports errors by longjmp: nothing is returned then.
    std::free(indices);
    std::free(rows);
    png_destroy_read_struct(png ? &png : nullptr, info ? &info : nullptr, nullptr);
    std::fclose(file);
    return nullptr;
  }
  png_init_io(png, file);
  png_set_sig_bytes(png, 8);
  png_read_info(png, info);
  if (png_get_color_type(png, info) != PNG_COLOR_TYPE_PALETTE || static_cast<int>(png_get_image_width(png, info)) != width ||
      static_cast<int>(png_get_image_height(png, info)) != height) {
    png_destroy_read_struct(&png, &info, nullptr);
    std::fclose(file);
    return nullptr;
  }
  png_set_packing(png);  // 1-, 2- and 4-bit indices to one byte each
  png_read_update_info(png, info);
  indices = static_cast<unsigned char*>(std::malloc(static_cast<size_t>(width) * height));
  rows = static_cast<png_bytep*>(std::malloc(sizeof(png_bytep) * height));
  if (indices && rows) {
    for (int y = 0; y < height; ++y) rows[y] = indices + static_cast<size_t>(y) * width;
    png_read_image(png, rows);
  } else {
    std::free(indices);
    indices = nullptr;
  }
  std::free(rows);
  png_destroy_read_struct(&png, &info, nullptr);
  std::fclose(file);
  return indices;
}

}  // namespace

extern "C" __attribute__((visibility("default"))) int vermeer_image_io_write(const vm_image_write_request* r, char* error,
                                                                             size_t error_size) {
  try {
    auto out = OIIO::ImageOutput::create(r->format_path);
    if (!out) return fail(error, error_size, OIIO::geterror());
    OIIO::ImageSpec spec(r->width, r->height, r->channels, type_of(r->type));
    if (r->alpha_channel >= 0) spec.alpha_channel = r->alpha_channel;
    if (r->srgb) spec.attribute("oiio:ColorSpace", "sRGB");
    // Otherwise OpenImageIO takes the pixels as premultiplied and divides
    // them by alpha itself for formats that store colour apart from it.
    if (r->unassociated_alpha) spec.attribute("oiio:UnassociatedAlpha", 1);
    if (!out->open(r->path, spec)) return fail(error, error_size, out->geterror());
    const bool wrote = out->write_image(type_of(r->type), r->pixels);
    const std::string write_error = wrote ? std::string() : out->geterror();
    const bool closed = out->close();
    if (!wrote) return fail(error, error_size, write_error);
    if (!closed) return fail(error, error_size, out->geterror());
    return 1;
  } catch (const std::exception& e) {
    return fail(error, error_size, e.what());
  } catch (...) {
    return fail(error, error_size, "unknown error in OpenImageIO");
  }
}

extern "C" __attribute__((visibility("default"))) int vermeer_image_io_read(const char* path, unsigned long long max_pixels,
                                                                            vm_image_read_result* result, char* error,
                                                                            size_t error_size) {
  try {
    // Alpha as the file stores it (PNG and TGA: unassociated), not
    // premultiplied: POV-Ray reads a pixel's colour apart from its alpha.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(path, &config);
    if (!in) return fail(error, error_size, OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    // The file's transfer curve: floating-point formats and files marked
    // linear are linear, a gamma the file states (PNG's gAMA) is a power
    // law, anything else is taken as sRGB (POV-Ray 3.7's default for
    // 8- and 16-bit files).
    float file_gamma = 0.0f;
    const std::string space = spec.get_string_attribute("oiio:ColorSpace");
    const float gamma = spec.get_float_attribute("oiio:Gamma", 0.0f);
    if (spec.format.is_floating_point() || space == "Linear" || space == "linear" || space.rfind("lin_", 0) == 0)
      file_gamma = 1.0f;
    else if (space != "sRGB" && gamma > 0.0f)
      file_gamma = gamma;
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0) return fail(error, error_size, "the image is empty");
    const unsigned long long image_pixels = static_cast<unsigned long long>(spec.width) * static_cast<unsigned long long>(spec.height);
    if (max_pixels != 0 && image_pixels > max_pixels) {
      const std::string message = std::to_string(spec.width) + " x " + std::to_string(spec.height) +
                                  " pixels is more than the limit of " + std::to_string(max_pixels) +
                                  " (raise it with --max-image-pixels)";
      return fail(error, error_size, message);
    }
    const size_t count = static_cast<size_t>(spec.width) * spec.height * spec.nchannels;
    auto* pixels = static_cast<float*>(std::malloc(count * sizeof(float)));
    if (!pixels) return fail(error, error_size, "out of memory");
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pixels)) {
      std::free(pixels);
      return fail(error, error_size, in->geterror());
    }
    result->width = spec.width;
    result->height = spec.height;
    result->channels = spec.nchannels;
    result->pixels = pixels;
    result->file_gamma = file_gamma;
    result->bits_per_sample =
        spec.format.is_floating_point() ? 32 : spec.get_int_attribute("oiio:BitsPerSample", static_cast<int>(spec.format.size()) * 8);
    result->indices = std::string(in->format_name()) == "png" ? palette_indices(path, spec.width, spec.height) : nullptr;
    return 1;
  } catch (const std::exception& e) {
    return fail(error, error_size, e.what());
  } catch (...) {
    return fail(error, error_size, "unknown error in OpenImageIO");
  }
}

extern "C" __attribute__((visibility("default"))) void vermeer_image_io_free(void* memory) { std::free(memory); }
