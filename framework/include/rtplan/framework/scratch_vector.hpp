#pragma once

// A std::vector for large buffers that are written before they are read: neighbour-query
// hits and arenas (FMT*'s Near lists). Two things differ from std::allocator's vector, and
// neither changes a value that is read:
//
// - resize() default-initialises, so new elements of a trivial type are left unwritten. The
//   queries compact their hits without a branch: they grow the output by every candidate they
//   scan, write each candidate's id, advance past the hits, and shrink it back. std::vector
//   would zero-fill each candidate's slot first.
// - A block of kLargeBlock bytes or more is 2 MiB-aligned and marked for transparent huge
//   pages (madvise MADV_HUGEPAGE, where the kernel has it), so that the kernel maps it 2 MiB
//   at a time on first use instead of 4 KiB. FMT*'s arena at 45 000 samples is about 9 MB:
//   about 1900 page faults fewer per plan, and a page fault costs microseconds in a virtual
//   machine (docs/benchmarks-issue-10-part-3.md). Small blocks come from operator new. The
//   first touch of a huge page zeroes all of it at once, so a real-time planner's tick should
//   not be the first to touch such a block (reserve and touch it in set-up).

#include <cstddef>
#include <memory>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

namespace rtplan {

namespace detail {
/// Bytes from which a block is allocated on huge pages, and their size.
inline constexpr std::size_t kLargeBlock = std::size_t{512} << 10;
inline constexpr std::size_t kHugePage = std::size_t{2} << 20;
void* allocateLarge(std::size_t bytes);
void deallocateLarge(void* p) noexcept;
}  // namespace detail

template <class T>
class ScratchAllocator {
 public:
  using value_type = T;
  static_assert(alignof(T) <= __STDCPP_DEFAULT_NEW_ALIGNMENT__, "over-aligned types");

  ScratchAllocator() noexcept = default;
  template <class U>
  ScratchAllocator(const ScratchAllocator<U>& /*other*/) noexcept {}  // rebinding: implicit

  T* allocate(std::size_t n) {
    if (n > static_cast<std::size_t>(-1) / sizeof(T)) {
      throw std::bad_array_new_length();
    }
    const std::size_t bytes = n * sizeof(T);
    return static_cast<T*>(bytes >= detail::kLargeBlock ? detail::allocateLarge(bytes)
                                                        : ::operator new(bytes));
  }
  void deallocate(T* p, std::size_t n) noexcept {
    if (n * sizeof(T) >= detail::kLargeBlock) {
      detail::deallocateLarge(p);
    } else {
      ::operator delete(p);
    }
  }

  /// Value-initialisation (resize, emplace_back()) default-initialises.
  template <class U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }

  friend bool operator==(const ScratchAllocator& /*a*/, const ScratchAllocator& /*b*/) {
    return true;
  }
  friend bool operator!=(const ScratchAllocator& /*a*/, const ScratchAllocator& /*b*/) {
    return false;
  }
};

template <class T>
using ScratchVector = std::vector<T, ScratchAllocator<T>>;

}  // namespace rtplan
