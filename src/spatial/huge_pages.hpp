// A hint to back a large buffer with transparent huge pages (2 MB), for the stages' biggest arrays: a
// fresh page's fault then zeroes 2 MB at once instead of 4 KB, and the TLB covers 512 times more of
// the array. Only a hint: where the kernel's mode is "never", the range was touched already or the
// call fails, nothing changes but the speed; the values never do.
#pragma once

#include <cstddef>
#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace brink {

inline void advise_huge_pages(const void* data, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
  if (bytes < 4 * kHuge) return;  // a few huge pages at most: not worth a split of the mapping
  const auto first = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t begin = (first + kHuge - 1) & ~(kHuge - 1), end = (first + bytes) & ~(kHuge - 1);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)data, (void)bytes;
#endif
}

}  // namespace brink
