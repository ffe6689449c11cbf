// Built once per INVALID_* case (invalid_<case>.so): a descriptor with the
// current ABI version but one defect that the loader must refuse.

#include <vermeer/plugin_abi.h>

namespace {

[[maybe_unused]] void* create(const void*, vm_error*) { return nullptr; }
[[maybe_unused]] void destroy(void*) {}

constexpr vm_param_decl param(const char* name, vm_param_type type, int positional, int required,
                              double default_value = 0) {
  return vm_param_decl{name, type, positional, required, {default_value, 0, 0, 0, 0}, nullptr, "a parameter"};
}

#define PARAMS_OK param("a", VM_PARAM_FLOAT, 0, 0)

#if defined(INVALID_NULL_KEYWORD)
#define KEYWORD nullptr
#define PARAMS PARAMS_OK
#elif defined(INVALID_BAD_KEYWORD)
#define KEYWORD "two words"
#define PARAMS PARAMS_OK
#elif defined(INVALID_BAD_KIND)
#define KIND static_cast<vm_plugin_kind>(7)
#define PARAMS PARAMS_OK
#elif defined(INVALID_BAD_TYPE)
#define PARAMS PARAMS_OK, param("b", static_cast<vm_param_type>(42), 0, 0)
#elif defined(INVALID_POSITIONAL_AFTER_NAMED)
#define PARAMS param("a", VM_PARAM_FLOAT, 1, 1), param("b", VM_PARAM_FLOAT, 0, 0), param("c", VM_PARAM_VECTOR, 1, 1)
#elif defined(INVALID_DUPLICATE_PARAM)
#define PARAMS PARAMS_OK, param("a", VM_PARAM_INT, 0, 0)
#elif defined(INVALID_REQUIRED_AFTER_OPTIONAL)
#define PARAMS param("a", VM_PARAM_FLOAT, 1, 0), param("b", VM_PARAM_FLOAT, 1, 1)
#elif defined(INVALID_FRACTIONAL_INT)
#define PARAMS param("steps", VM_PARAM_INT, 0, 0, 2.5)
#elif defined(INVALID_NO_CREATE)
#define CREATE nullptr
#define PARAMS PARAMS_OK
#elif defined(INVALID_NO_DESTROY)
#define DESTROY nullptr
#define PARAMS PARAMS_OK
#else
#error "define one INVALID_* case"
#endif

#ifndef KEYWORD
#define KEYWORD "test_invalid"
#endif
#ifndef KIND
#define KIND VM_PLUGIN_PRIMITIVE
#endif
#ifndef CREATE
#define CREATE create
#endif
#ifndef DESTROY
#define DESTROY destroy
#endif

const vm_param_decl kParams[] = {PARAMS};

const vm_plugin_descriptor kDescriptor = {
    VERMEER_PLUGIN_ABI_VERSION,
    KIND,
    KEYWORD,
    "a defective descriptor",
    kParams,
    static_cast<uint32_t>(sizeof kParams / sizeof kParams[0]),
    CREATE,
    DESTROY,
};

}  // namespace

extern "C" __attribute__((visibility("default"))) const vm_plugin_descriptor* vermeer_plugin_descriptor(void) {
  return &kDescriptor;
}
