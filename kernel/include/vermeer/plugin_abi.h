#ifndef VERMEER_PLUGIN_ABI_H
#define VERMEER_PLUGIN_ABI_H
/*
 * The binary boundary between Vermeer and a plugin: plain C, so that the
 * loader can read a plugin's declaration before trusting anything else in
 * it. A plugin exports exactly one symbol, vermeer_plugin_descriptor(),
 * returning a pointer to a static descriptor. The loader refuses a
 * descriptor whose abi_version differs from VERMEER_PLUGIN_ABI_VERSION.
 *
 * No C++ exception crosses this boundary: create() reports failure by
 * returning NULL and writing a message into the caller's buffer.
 */
#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Bump on any change to this file or to the C++ interfaces the created
 * objects implement (primitive.hpp, camera.hpp, light.hpp, parameters.hpp). */
#define VERMEER_PLUGIN_ABI_VERSION 12u /* 2: Primitive::all_hits; 3: triangles, VM_PARAM_VECTOR_LIST;
                                          4: ParameterMap::warn; 5: VM_PARAM_FILE, VM_PARAM_FUNCTION (vermeer/function.hpp);
                                          6: VectorList shared (copy on write); 7: Light::area_grid;
                                          8: SurfaceHit::lift_front/lift_back;
                                          9: VM_PARAM_IMAGE (vermeer/image.hpp);
                                          10: Function::pigment_reads, sources, FunctionOpCode::Read;
                                          11: SurfaceHit::texture, texture_weight (per-face textures);
                                          12: AreaLightGrid::area_illumination */

#define VERMEER_PLUGIN_ENTRY_SYMBOL "vermeer_plugin_descriptor"

typedef enum vm_plugin_kind {
  VM_PLUGIN_PRIMITIVE = 1,
  VM_PLUGIN_CAMERA = 2,
  VM_PLUGIN_LIGHT = 3
} vm_plugin_kind;

typedef enum vm_param_type {
  VM_PARAM_FLOAT = 1,   /* a float expression */
  VM_PARAM_INT = 2,     /* a float expression that must be whole */
  VM_PARAM_VECTOR = 3,  /* a 3-vector; a float f is promoted to <f,f,f> */
  VM_PARAM_COLOR = 4,   /* a colour (rgbft); a vector promotes to rgb */
  VM_PARAM_STRING = 5,
  VM_PARAM_BOOL = 6,    /* a flag: the keyword alone means on; may take a boolean */
  /* A list in POV-Ray's block form, `name { count, v1, v2, ... }` (mesh2's
   * vertex_vectors, face_indices, ...), the count checked by the language;
   * or, as the last positional parameter, every value after the other
   * positionals (prism's and lathe's points; the plugin checks their count).
   * Each item a vector (2-vectors get z = 0, floats f become <f,f,f>).
   * Default: empty. */
  VM_PARAM_VECTOR_LIST = 7,
  /* A file name the language finds as it finds #include files (beside the
   * including file, beside the scene, then on the library path); the value
   * is the found path, a string. A file not found is the scene's error at
   * the name. default_string, if set, is an extension tried when
   * the name as written is not found (".ttf": POV-Ray's `ttf "cyrvetic"`). */
  VM_PARAM_FILE = 8,
  /* A user function, `name { function { ... } }` or a declared function
   * (POV-Ray 3.7, "User-Defined Functions"), compiled by the language; the
   * value is a vermeer::FunctionRef the plugin evaluates (function.hpp).
   * Named only. No default. */
  VM_PARAM_FUNCTION = 9,
  /* An image file, found as VM_PARAM_FILE is; the kernel reads it (through
   * its image-file module) and the plugin gets its pixels, a
   * vermeer::ImageRef (image.hpp). An unreadable file is the scene's error
   * at the name. default_string as for VM_PARAM_FILE. */
  VM_PARAM_IMAGE = 10
} vm_param_type;

typedef struct vm_param_decl {
  const char* name;        /* keyword in the scene; for positionals a name for messages */
  vm_param_type type;
  int positional;          /* nonzero: given in order, without its keyword, before named ones */
  int required;            /* nonzero: no default; missing is an error */
  double default_value[5]; /* float/int: [0]; vector: [0..2]; colour: rgbft; bool: [0] */
  const char* default_string;
  const char* description; /* one line, for `vermeer plugins` and docs/plugins/ */
} vm_param_decl;

/* Why create() failed; file/line/column name the offending parameter
 * (line 0 when the failure is not about one value). */
typedef struct vm_error {
  char message[1024];
  char file[1024];
  int line;
  int column;
} vm_error;

typedef struct vm_plugin_descriptor {
  uint32_t abi_version;    /* VERMEER_PLUGIN_ABI_VERSION of the SDK it was built with */
  vm_plugin_kind kind;
  const char* keyword;     /* the scene-language keyword it registers */
  const char* summary;     /* one line */
  const vm_param_decl* params;
  uint32_t param_count;
  /* Builds the object from a vermeer::ParameterMap (passed as an opaque
   * pointer). Returns a vermeer::Primitive*, Camera* or Light* according to
   * kind, or NULL with the reason in *error. */
  void* (*create)(const void* parameters, struct vm_error* error);
  void (*destroy)(void* object);
} vm_plugin_descriptor;

typedef const vm_plugin_descriptor* (*vm_plugin_entry_fn)(void);

#ifdef __cplusplus
}
#endif

#endif
