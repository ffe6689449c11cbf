// bad_abi: a descriptor written by hand, as if built against a newer SDK.
// The loader must refuse it from abi_version alone, naming both versions.

#include <vermeer/plugin_abi.h>

namespace {

void* create(const void*, vm_error*) { return nullptr; }
void destroy(void*) {}

const vm_plugin_descriptor kDescriptor = {
    VERMEER_PLUGIN_ABI_VERSION + 1, VM_PLUGIN_PRIMITIVE, "future_ball", "from a newer SDK", nullptr, 0, create, destroy,
};

}  // namespace

extern "C" __attribute__((visibility("default"))) const vm_plugin_descriptor* vermeer_plugin_descriptor(void) {
  return &kDescriptor;
}
