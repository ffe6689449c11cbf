#pragma once
// The loaded image-file module (kernel/image_io/): found beside the
// executable in an install, or at its path in the build tree.

#include "../image_io/image_io_abi.h"

namespace vermeer {

struct ImageIoModule {
  vm_image_write_fn write = nullptr;
  vm_image_read_fn read = nullptr;
  vm_image_free_fn free = nullptr;
};

/// Waits for the module (loading it now if preload_image_io() was not
/// called). Throws KernelError when it cannot be loaded.
const ImageIoModule& image_io_module();

}  // namespace vermeer
