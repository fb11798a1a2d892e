#pragma once

// Room for a planner's per-node arrays, claimed before the first tick.
//
// A tree that grows by push_back copies each array whenever it doubles: O(n) inside a single
// iteration. Even reserved memory costs something on first use, because the kernel maps each
// 4 KiB page on its first write: about 9 us per page on the CI machines (a paravirtualised
// guest), so that 14 arrays crossing a page boundary in the same iteration cost 100+ us.
// reserveTouched() does both up front: it reserves `n` elements and writes every page once.

#include <cstddef>
#include <vector>

namespace rtplan::planner_kit {

/// Reserves room for `n` elements of `v` and touches it; `v` keeps its contents.
template <class T>
void reserveTouched(std::vector<T>& v, std::size_t n) {
  if (n <= v.size()) {
    return;
  }
  const std::size_t kept = v.size();
  v.reserve(n);
  v.resize(n);
  // Value-initialisation writes nothing for a type whose default constructor leaves it
  // uninitialised (Eigen's vectors), so one byte of every page is written explicitly, with
  // the value it holds: the objects are unchanged, and an unsigned char may be read even
  // when indeterminate.
  constexpr std::size_t kPage = 4096;
  auto* bytes = reinterpret_cast<volatile unsigned char*>(v.data() + kept);
  const std::size_t length = (n - kept) * sizeof(T);
  for (std::size_t i = 0; i < length; i += kPage) {
    bytes[i] = bytes[i];
  }
  v.resize(kept);
}

}  // namespace rtplan::planner_kit
