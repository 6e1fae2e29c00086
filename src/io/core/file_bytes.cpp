#include "io/core/file_bytes.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "io/core/io_error.hpp"

namespace brink::io {

namespace {

// Closes the descriptor on every exit path.
struct Descriptor {
  int fd;
  ~Descriptor() { ::close(fd); }
};

}  // namespace

void refuse_irregular(const std::filesystem::path& path, unsigned mode) {
  if (S_ISDIR(mode)) throw_input(path, "is a directory, not a particle file");
  if (S_ISFIFO(mode)) throw_input(path, "is a FIFO (named pipe), not a regular file");
  if (!S_ISREG(mode)) throw_input(path, "is not a regular file (a device or socket)");
}

void require_regular_file(const std::filesystem::path& path) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) throw_input(path, "cannot open: {}", std::strerror(errno));
  refuse_irregular(path, info.st_mode);
}

FileBytes::FileBytes(const std::filesystem::path& path) {
  // O_NONBLOCK: opening a FIFO for reading would otherwise wait for a writer forever.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) throw_input(path, "cannot open: {}", std::strerror(errno));
  Descriptor guard{fd};
  struct stat info {};
  if (::fstat(fd, &info) != 0) throw_input(path, "cannot stat: {}", std::strerror(errno));
  refuse_irregular(path, info.st_mode);
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  size_ = static_cast<std::size_t>(info.st_size);
  data_ = allocate_huge(size_ + 1);
  std::size_t done = 0;
  while (done < size_) {
    const ssize_t got = ::read(fd, data_.get() + done, size_ - done);
    if (got < 0) {
      if (errno == EINTR) continue;
      throw_input(path, "byte {}: read failed: {}", done, std::strerror(errno));
    }
    if (got == 0) break;  // the file shrank while we read it: parse what is there
    done += static_cast<std::size_t>(got);
  }
  size_ = done;
  data_[size_] = '\0';  // lets the text parsers look one past the end safely
}

}  // namespace brink::io
