// Loading the image-file module on a background thread, and the simple
// read/write entry points over it (PNG files are written without it:
// png_writer.hpp).
#include "image_io_module.hpp"
#include "png_writer.hpp"

#include <vermeer/kernel/error.hpp>
#include <vermeer/kernel/image_io.hpp>

#include <dlfcn.h>

#include <atomic>

#include <future>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace fs = std::filesystem;

namespace vermeer {
namespace {

struct LoadOutcome {
  ImageIoModule module;
  std::string error;  ///< empty when loaded
};

/// Where the module may be: the install layout beside the running
/// executable first, then the build tree.
std::vector<fs::path> module_candidates() {
  std::vector<fs::path> out;
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) out.push_back((self.parent_path() / VERMEER_IMAGE_IO_FROM_BIN).lexically_normal());
  out.emplace_back(VERMEER_IMAGE_IO_BUILD_PATH);
  return out;
}

LoadOutcome load_module() {
  LoadOutcome outcome;
  std::string tried;
  for (const fs::path& candidate : module_candidates()) {
    std::error_code ec;
    if (!fs::is_regular_file(candidate, ec)) {
      tried += "\n  " + candidate.string() + ": not found";
      continue;
    }
    // Never closed: OpenImageIO keeps threads and static state for the
    // life of the process.
    void* handle = dlopen(candidate.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      tried += "\n  " + candidate.string() + ": " + dlerror();
      continue;
    }
    outcome.module.write = reinterpret_cast<vm_image_write_fn>(dlsym(handle, VERMEER_IMAGE_IO_WRITE));
    outcome.module.read = reinterpret_cast<vm_image_read_fn>(dlsym(handle, VERMEER_IMAGE_IO_READ));
    outcome.module.free = reinterpret_cast<vm_image_free_fn>(dlsym(handle, VERMEER_IMAGE_IO_FREE));
    if (outcome.module.write && outcome.module.read && outcome.module.free) return outcome;
    tried += "\n  " + candidate.string() + ": not Vermeer's image module (missing entry points)";
  }
  outcome.error = "cannot load the image-file module (OpenImageIO); tried:" + tried;
  return outcome;
}

std::once_flag g_started;
std::shared_future<LoadOutcome> g_outcome;

void start_loading() {
  std::call_once(g_started, [] {
    std::packaged_task<LoadOutcome()> task(load_module);
    g_outcome = task.get_future().share();
    std::thread(std::move(task)).detach();
  });
}

}  // namespace

void preload_image_io() { start_loading(); }

const ImageIoModule& image_io_module() {
  start_loading();
  const LoadOutcome& outcome = g_outcome.get();
  if (!outcome.error.empty()) throw KernelError(outcome.error);
  return outcome.module;
}

namespace {
std::atomic<unsigned long long> g_input_pixel_limit{1ull << 26};
}  // namespace

void set_input_image_pixel_limit(unsigned long long pixels) { g_input_pixel_limit = pixels; }
unsigned long long input_image_pixel_limit() { return g_input_pixel_limit; }

FloatImage read_image_file(const fs::path& path) {
  const ImageIoModule& io = image_io_module();
  vm_image_read_result result{};
  char error[1024] = "";
  if (!io.read(path.c_str(), g_input_pixel_limit, &result, error, sizeof error))
    throw KernelError("cannot read image '" + path.string() + "': " + error);
  FloatImage image;
  image.width = result.width;
  image.height = result.height;
  image.channels = result.channels;
  image.file_gamma = result.file_gamma;
  image.pixels.assign(result.pixels,
                      result.pixels + static_cast<size_t>(result.width) * result.height * result.channels);
  io.free(result.pixels);
  image.bits_per_sample = result.bits_per_sample;
  if (result.indices) {
    image.palette_indices.assign(result.indices, result.indices + static_cast<size_t>(result.width) * result.height);
    io.free(result.indices);
  }
  return image;
}

void write_image_file(const fs::path& path, const FloatImage& image) {
  std::vector<unsigned char> bytes(image.pixels.size());
  for (size_t i = 0; i < bytes.size(); ++i) {
    const float v = image.pixels[i] < 0.0f ? 0.0f : image.pixels[i] > 1.0f ? 1.0f : image.pixels[i];
    bytes[i] = static_cast<unsigned char>(v * 255.0f + 0.5f);
  }
  if (is_png_path(path)) {
    const std::string error =
        write_png(path, PngPixels{image.width, image.height, image.channels, 8, bytes.data()}, PngTransfer::unstated);
    if (!error.empty()) throw KernelError("cannot write image '" + path.string() + "': " + error);
    return;
  }
  const vm_image_write_request request{path.c_str(), path.c_str(), image.width, image.height, image.channels, -1,
                                       VM_IMAGE_UINT8, bytes.data(), 0, 1};
  char error[1024] = "";
  if (!image_io_module().write(&request, error, sizeof error))
    throw KernelError("cannot write image '" + path.string() + "': " + error);
}

}  // namespace vermeer
