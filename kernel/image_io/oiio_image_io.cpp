// The image-file module: reading and writing through OpenImageIO, behind
// the C boundary of image_io_abi.h.
#include "image_io_abi.h"

#include <OpenImageIO/imageio.h>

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

}  // namespace

extern "C" __attribute__((visibility("default"))) int vermeer_image_io_write(const vm_image_write_request* r, char* error,
                                                                             size_t error_size) {
  try {
    auto out = OIIO::ImageOutput::create(r->format_path);
    if (!out) return fail(error, error_size, OIIO::geterror());
    OIIO::ImageSpec spec(r->width, r->height, r->channels, type_of(r->type));
    if (r->alpha_channel >= 0) spec.alpha_channel = r->alpha_channel;
    if (r->srgb) spec.attribute("oiio:ColorSpace", "sRGB");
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

extern "C" __attribute__((visibility("default"))) int vermeer_image_io_read(const char* path, vm_image_read_result* result,
                                                                            char* error, size_t error_size) {
  try {
    auto in = OIIO::ImageInput::open(path);
    if (!in) return fail(error, error_size, OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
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
    return 1;
  } catch (const std::exception& e) {
    return fail(error, error_size, e.what());
  } catch (...) {
    return fail(error, error_size, "unknown error in OpenImageIO");
  }
}

extern "C" __attribute__((visibility("default"))) void vermeer_image_io_free(float* pixels) { std::free(pixels); }
