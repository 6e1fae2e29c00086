// Runs a piece of work in a forked child process, for third-party readers that are not safe on damaged
// files: libhdf5 1.10.8 dereferences null, divides by zero and corrupts its heap on some fuzzed PySPH
// files (brink checks what it can first, see hdf5_superblock.hpp, but the library's checks are its own).
// A crash in the child ends only the child, and the caller gets an InputError naming the file.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>

namespace brink::io {

// Where the child writes its result: a memory file (memfd) the parent reads once the child has ended,
// so the two never wait on each other, and faster than a pipe (docs/performance.md, "Measured choices").
class ChildOutput {
 public:
  explicit ChildOutput(int fd) : fd_(fd) {}
  // The first write says "a result follows": until then the work may still end in an error.
  void write(const void* data, std::size_t size);
  bool started() const { return started_; }

 private:
  int fd_;
  bool started_ = false;
};

// The parent's end: reads exactly what the child wrote, in the same pieces, straight into the caller's
// buffers. Throws InputError naming the file when the child wrote less.
class ChildInput {
 public:
  ChildInput(int fd, const std::filesystem::path& path) : fd_(fd), path_(path) {}
  void read(void* data, std::size_t size);

 private:
  int fd_;
  const std::filesystem::path& path_;
};

// Calls `work` in a child process and `receive` here with what it writes. An InputError, InternalError
// or bad_alloc thrown by `work` is thrown here again with the same message; a child ended by a signal
// (a crash inside the library) becomes an InputError naming `path` and `library`.
void run_in_child(const std::filesystem::path& path, const char* library,
                  const std::function<void(ChildOutput&)>& work,
                  const std::function<void(ChildInput&)>& receive);

// False when BRINK_IN_PROCESS is set in the environment: the fuzz harnesses, which need the library's
// code in their own process to see its coverage, and debugging sessions.
bool child_processes_enabled();

}  // namespace brink::io
