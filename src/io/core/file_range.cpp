#include "io/core/file_range.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <new>

#include "io/core/huge_pages.hpp"
#include "io/core/io_error.hpp"

namespace brink::io {

RangeFile::RangeFile(const std::filesystem::path& path) : path_(path) {
  fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd_ < 0) throw_input(path, "cannot open: {}", std::strerror(errno));
  struct stat info {};
  if (::fstat(fd_, &info) != 0) {
    const int error = errno;
    ::close(fd_);
    throw_input(path, "cannot stat: {}", std::strerror(error));
  }
  if (!S_ISREG(info.st_mode)) {
    ::close(fd_);
    throw_input(path, "is not a regular file");
  }
  size_ = static_cast<std::size_t>(info.st_size);
}

RangeFile::~RangeFile() {
  ::close(fd_);
}

std::size_t RangeFile::read(std::size_t offset, std::size_t count, char* out) const {
  std::size_t done = 0;
  while (done < count) {
    const ssize_t got = ::pread(fd_, out + done, count - done, static_cast<off_t>(offset + done));
    if (got < 0) {
      if (errno == EINTR) continue;
      throw_input(path_, "byte {}: read failed: {}", offset + done, std::strerror(errno));
    }
    if (got == 0) break;
    done += static_cast<std::size_t>(got);
  }
  return done;
}

PageBuffer::PageBuffer(std::size_t size) : size_(size) {
  if (size == 0) return;
  void* p = ::mmap(nullptr, size, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (p == MAP_FAILED) throw std::bad_alloc();
  data_ = static_cast<char*>(p);
  if (size >= huge_page_threshold) advise_huge_pages(data_, size);
}

PageBuffer::~PageBuffer() {
  if (data_) ::munmap(data_, size_);
}

}  // namespace brink::io
