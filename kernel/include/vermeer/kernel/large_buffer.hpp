#pragma once
// An allocator for the per-pixel buffers of a render (the film, the +AM2
// corner grid, the image being written): blocks of 2 MiB and more are
// mapped in transparent huge pages. On the kernels we run on, every first
// touch of a 4 KiB page is a page fault, and in a virtual machine each is
// dear: zeroing a 1920 x 1440 film (64 bytes a pixel, 177 MB) took 0.55-1.0 s
// of one core in 4 KiB pages and 0.025 s in huge pages (docs/performance.md,
// "Per-pixel buffers in huge pages"). The memory holds the same values
// either way; only the page size differs.

#include <cstddef>
#include <new>
#include <vector>

namespace vermeer {

/// Allocates `bytes` (below 2 MiB: operator new; from 2 MiB: 2 MiB aligned,
/// advised as huge pages). Throws std::bad_alloc when out of memory.
void* allocate_large_block(std::size_t bytes);
/// Frees a block from allocate_large_block with the same `bytes`.
void free_large_block(void* block, std::size_t bytes) noexcept;

template <class T>
struct LargeBufferAllocator {
  using value_type = T;
  LargeBufferAllocator() = default;
  template <class U>
  LargeBufferAllocator(const LargeBufferAllocator<U>&) noexcept {}
  T* allocate(std::size_t n) {
    if (n > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_array_new_length();
    static_assert(alignof(T) <= __STDCPP_DEFAULT_NEW_ALIGNMENT__, "over-aligned types are not supported");
    return static_cast<T*>(allocate_large_block(n * sizeof(T)));
  }
  void deallocate(T* p, std::size_t n) noexcept { free_large_block(p, n * sizeof(T)); }
  template <class U>
  bool operator==(const LargeBufferAllocator<U>&) const noexcept { return true; }
};

/// A std::vector whose storage, when large, lives in huge pages.
template <class T>
using LargeBuffer = std::vector<T, LargeBufferAllocator<T>>;

}  // namespace vermeer
