// Large buffers backed by transparent huge pages where the kernel allows it. First touching a fresh
// 4 KiB page costs a fault, and on some virtual machines those faults dominated reading a large file;
// with 2 MiB pages they all but vanish (docs/performance.md, "Measured choices"). Only a hint:
// without THP everything works as before.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

namespace brink::io {

// Buffers below this size are left alone.
inline constexpr std::size_t huge_page_threshold = std::size_t{4} << 20;

// Marks the 2 MiB-aligned part of [data, data + bytes) for huge pages.
void advise_huge_pages(void* data, std::size_t bytes);

// vector.resize(count), with the new storage advised for huge pages before it is first touched.
template <typename T>
void resize_huge(std::vector<T>& vector, std::size_t count) {
  if (count * sizeof(T) >= huge_page_threshold && vector.capacity() < count) {
    vector.reserve(count);
    advise_huge_pages(vector.data(), count * sizeof(T));
  }
  vector.resize(count);
}

template <typename T>
void reserve_huge(std::vector<T>& vector, std::size_t count) {
  if (count * sizeof(T) >= huge_page_threshold && vector.capacity() < count) {
    vector.reserve(count);
    advise_huge_pages(vector.data(), count * sizeof(T));
  }
  vector.reserve(count);
}

// Raw bytes from std::aligned_alloc, freed with std::free.
struct FreeDeleter {
  void operator()(char* data) const;
};
using HugeBuffer = std::unique_ptr<char[], FreeDeleter>;

// An uninitialised buffer of `bytes` bytes, 2 MiB aligned and advised for huge pages when large.
HugeBuffer allocate_huge(std::size_t bytes);

}  // namespace brink::io
