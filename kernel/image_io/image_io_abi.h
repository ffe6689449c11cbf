#ifndef VERMEER_IMAGE_IO_ABI_H
#define VERMEER_IMAGE_IO_ABI_H
/*
 * The boundary between the kernel and its image-file module, the one piece
 * of Vermeer that links OpenImageIO. OpenImageIO brings some 260 shared
 * libraries whose symbol binding costs 0.6-0.7 s of CPU (docs/performance.md);
 * kept in a module, it is loaded only for formats other than PNG output (which
 * the kernel writes with libpng) and for reading images, in the background
 * while a render runs (kernel/src/image_io.cpp). Internal: same build, same ABI.
 */
#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

enum { VM_IMAGE_UINT8 = 0, VM_IMAGE_UINT16 = 1, VM_IMAGE_FLOAT = 2 };

typedef struct vm_image_write_request {
  const char* path;         /* where to write */
  const char* format_path;  /* whose extension chooses the format */
  int width, height, channels, alpha_channel; /* alpha_channel -1: none */
  int type;                 /* VM_IMAGE_* of pixels */
  const void* pixels;       /* row-major from the top row, interleaved channels */
  int srgb;                 /* mark the file as sRGB-encoded */
  int unassociated_alpha;   /* colour is stored apart from alpha (not premultiplied) */
} vm_image_write_request;

typedef struct vm_image_read_result {
  int width, height, channels;
  float* pixels;            /* malloc'd; free with vermeer_image_io_free; alpha unassociated */
  float file_gamma;         /* how the file encodes its values: 0 sRGB, else a power law (1: linear) */
  int bits_per_sample;      /* the file's depth per channel (8, 16; 32 for floating point) */
  unsigned char* indices;   /* a palette file's (PNG colour type 3) indices, one per pixel from the top
                               row, malloc'd (free with vermeer_image_io_free); NULL for other files */
} vm_image_read_result;

#define VERMEER_IMAGE_IO_WRITE "vermeer_image_io_write"
#define VERMEER_IMAGE_IO_READ "vermeer_image_io_read"
#define VERMEER_IMAGE_IO_FREE "vermeer_image_io_free"

/* Each returns 1 on success, 0 with a message in error[0..error_size). */
typedef int (*vm_image_write_fn)(const vm_image_write_request* request, char* error, size_t error_size);
/* read refuses (before allocating) an image of more than max_pixels pixels; 0: no limit. */
typedef int (*vm_image_read_fn)(const char* path, unsigned long long max_pixels, vm_image_read_result* result,
                                char* error, size_t error_size);
typedef void (*vm_image_free_fn)(void* memory);

#ifdef __cplusplus
}
#endif

#endif
