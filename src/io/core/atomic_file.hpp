// An output file that appears complete or not at all: bytes go to a temporary file beside the target,
// which commit() syncs to disk and renames over it; destroying an uncommitted AtomicFile removes the
// temporary. The temporary is named ".NAME.tmp-PID-SERIAL" (NAME shortened so the whole stays
// within NAME_MAX); a new AtomicFile for the same target removes those of processes that are gone.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string_view>
#include <vector>

namespace brink::io {

class AtomicFile {
 public:
  // Throws InputError naming the target when its directory does not exist, the target is a directory,
  // or the temporary cannot be created there.
  explicit AtomicFile(std::filesystem::path target);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  // Buffered appends; a failed write (disk full, quota, file size limit) throws InputError naming
  // the target and the byte offset: the environment, not brink, is at fault.
  void append(const void* data, std::size_t size);
  void append(std::string_view text) { append(text.data(), text.size()); }

  // Flushes, fsyncs and closes the temporary, so that finish() cannot fail for want of space.
  void finish();
  // finish() if not done yet, then renames the temporary onto the target and fsyncs the folder.
  void commit();

  const std::filesystem::path& target() const { return target_; }
  const std::filesystem::path& temporary() const { return temporary_; }

 private:
  void flush();
  void write_all(const char* data, std::size_t size);

  std::filesystem::path target_;
  std::filesystem::path temporary_;
  int fd_ = -1;
  int slot_ = -1;  // in the signal handler's list of temporaries
  std::vector<char> buffer_;
  std::size_t written_ = 0;  // bytes already handed to the kernel
  bool committed_ = false;
};

// Installs handlers for the signals that end a process by default (SIGINT, SIGTERM, SIGHUP, SIGQUIT,
// SIGUSR1, SIGUSR2, SIGALRM, SIGPIPE, SIGXCPU, SIGVTALRM, SIGPROF; those not ignored already) that
// remove the temporaries of unfinished AtomicFiles, then end the process by the same signal. For
// programs (the CLI); a library leaves signals alone.
void remove_temporaries_on_signals();

// Throws InputError naming `target` when it is a FIFO, device or socket, or a symlink to one: the
// final rename would replace it by a regular file (a named pipe a reader waits on, a device node).
// AtomicFile checks on creation and again before the rename; the CLI also before any work.
void refuse_special_target(const std::filesystem::path& target);

// The temporary's name for `target_name` written by process `pid`, the serial-th of that process.
std::string temporary_name(std::string_view target_name, long pid, unsigned serial);

}  // namespace brink::io
