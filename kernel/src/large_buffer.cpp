// Huge-page blocks for per-pixel buffers (large_buffer.hpp says why).
// madvise(MADV_HUGEPAGE) is advice: where transparent huge pages are off,
// the block is ordinary memory and nothing else changes.
#include <vermeer/kernel/large_buffer.hpp>

#include <cstdlib>
#include <sys/mman.h>

namespace vermeer {
namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;

std::size_t rounded_to_huge_pages(std::size_t bytes) { return (bytes + kHugePage - 1) / kHugePage * kHugePage; }

}  // namespace

void* allocate_large_block(std::size_t bytes) {
  if (bytes < kHugePage) return ::operator new(bytes);
  const std::size_t size = rounded_to_huge_pages(bytes);
  if (size < bytes) throw std::bad_alloc();
  void* block = std::aligned_alloc(kHugePage, size);
  if (!block) throw std::bad_alloc();
#ifdef MADV_HUGEPAGE
  ::madvise(block, size, MADV_HUGEPAGE);
#endif
  return block;
}

void free_large_block(void* block, std::size_t bytes) noexcept {
  if (!block) return;
  if (bytes < kHugePage) {
    ::operator delete(block);
    return;
  }
  std::free(block);
}

}  // namespace vermeer
