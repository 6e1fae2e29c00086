#include "io/core/huge_pages.hpp"

#include <sys/mman.h>

#include <cstdint>
#include <cstdlib>
#include <new>

namespace brink::io {

namespace {
constexpr std::uintptr_t huge_page = std::uintptr_t{2} << 20;
}

void advise_huge_pages(void* data, std::size_t bytes) {
  const auto begin = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t first = (begin + huge_page - 1) & ~(huge_page - 1);
  const std::uintptr_t last = (begin + bytes) & ~(huge_page - 1);
  if (last > first)
    ::madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);  // a hint: ignore failure
}

void FreeDeleter::operator()(char* data) const {
  std::free(data);
}

HugeBuffer allocate_huge(std::size_t bytes) {
  if (bytes < huge_page_threshold) {
    void* data = std::malloc(bytes == 0 ? 1 : bytes);
    if (data == nullptr) throw std::bad_alloc();
    return HugeBuffer(static_cast<char*>(data));
  }
  const std::size_t rounded = (bytes + huge_page - 1) & ~(huge_page - 1);
  void* data = std::aligned_alloc(huge_page, rounded);
  if (data == nullptr) throw std::bad_alloc();
  advise_huge_pages(data, rounded);
  return HugeBuffer(static_cast<char*>(data));
}

}  // namespace brink::io
