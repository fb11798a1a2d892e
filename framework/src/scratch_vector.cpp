#include "rtplan/framework/scratch_vector.hpp"

#include <cstdlib>
#include <new>

#include <sys/mman.h>

namespace rtplan::detail {

void* allocateLarge(std::size_t bytes) {
  // aligned_alloc wants a multiple of the alignment; the rest of the last huge page is
  // mapped but never touched by the vector.
  const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
  void* p = std::aligned_alloc(kHugePage, rounded);
  if (p == nullptr) {
    throw std::bad_alloc();
  }
#ifdef MADV_HUGEPAGE
  // Advice only: where transparent huge pages are off, the block is mapped 4 KiB at a time.
  (void)::madvise(p, rounded, MADV_HUGEPAGE);
#endif
  return p;
}

void deallocateLarge(void* p) noexcept { std::free(p); }  // aligned_alloc's counterpart

}  // namespace rtplan::detail
