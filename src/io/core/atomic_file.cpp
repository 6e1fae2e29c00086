#include "io/core/atomic_file.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <string>
#include <system_error>

#include "io/core/io_error.hpp"

namespace brink::io {

namespace {

constexpr std::size_t buffer_capacity = std::size_t{1} << 20;

// Distinguishes the temporaries of concurrent writes from one process.
std::atomic<unsigned> temporary_serial{0};

// The temporaries a signal handler must remove. Fixed storage: a handler may not allocate. A slot is
// free (0), being filled (1) or holds a path (2); the handler only reads slots in state 2.
constexpr int kSlots = 64;
struct Slot {
  std::atomic<int> state{0};
  char path[PATH_MAX];
};
std::array<Slot, kSlots> pending;

int register_temporary(const std::filesystem::path& path) {
  const std::string& text = path.native();
  if (text.size() >= PATH_MAX) return -1;
  for (int i = 0; i < kSlots; ++i) {
    int expected = 0;
    if (!pending[i].state.compare_exchange_strong(expected, 1)) continue;
    std::memcpy(pending[i].path, text.c_str(), text.size() + 1);
    pending[i].state.store(2);
    return i;
  }
  return -1;  // more than kSlots open outputs: this one is not cleaned up on a signal
}

void release(int slot) {
  if (slot >= 0) pending[slot].state.store(0);
}

extern "C" void remove_and_reraise(int signal) {
  for (Slot& slot : pending)
    if (slot.state.load() == 2) ::unlink(slot.path);
  ::signal(signal, SIG_DFL);
  ::raise(signal);
}

constexpr std::string_view kTag = ".tmp-";

// The target's name cut so that "." + name + the longest suffix (".tmp-" and two 10-digit numbers)
// fits in NAME_MAX: a 250-character output name was refused as too long.
std::string shortened(std::string_view target_name) {
  constexpr std::size_t longest_suffix = 5 + 10 + 1 + 10;
  return std::string(target_name.substr(0, NAME_MAX - 1 - longest_suffix));
}

// Removes ".NAME.tmp-PID-N" files in `directory` whose process no longer exists (after a SIGKILL or a
// power cut). A live PID, ours or another's, keeps its file: it may still be writing.
void remove_stale_temporaries(const std::filesystem::path& directory, std::string_view target_name) {
  const std::string prefix = fmt::format(".{}{}", shortened(target_name), kTag);
  DIR* dir = ::opendir(directory.c_str());
  if (dir == nullptr) return;
  while (const dirent* entry = ::readdir(dir)) {
    const std::string_view name = entry->d_name;
    if (!name.starts_with(prefix)) continue;
    const std::string_view rest = name.substr(prefix.size());
    const std::size_t dash = rest.find('-');
    if (dash == 0 || dash == std::string_view::npos) continue;
    long pid = 0;
    bool digits = true;
    for (const char c : rest.substr(0, dash)) {
      digits = digits && c >= '0' && c <= '9' && pid < 1000000000L;
      pid = pid * 10 + (c - '0');
    }
    if (!digits || pid <= 0 || pid == ::getpid()) continue;
    if (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) ::unlinkat(::dirfd(dir), entry->d_name, 0);
  }
  ::closedir(dir);
}

// What `mode` is when not a regular file ("" when it is one, or a directory: refused elsewhere).
const char* special_kind(mode_t mode) {
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "";
}

}  // namespace

void refuse_special_target(const std::filesystem::path& target) {
  struct stat info {};
  if (::lstat(target.c_str(), &info) != 0) return;                          // not there yet: a new file
  if (S_ISLNK(info.st_mode) && ::stat(target.c_str(), &info) != 0) return;  // dangling: replaced
  const std::string_view kind = special_kind(info.st_mode);
  if (!kind.empty()) throw_input(target, "not a regular file ({}): brink writes only regular files", kind);
}

std::string temporary_name(std::string_view target_name, long pid, unsigned serial) {
  return fmt::format(".{}{}{}-{}", shortened(target_name), kTag, pid, serial);
}

void remove_temporaries_on_signals() {
  struct sigaction action {};
  action.sa_handler = remove_and_reraise;
  sigemptyset(&action.sa_mask);
  // Every signal whose default action ends the process (SIGQUIT and SIGUSR1 once left the temporary),
  // but only where that default is in force: a signal the caller ignores (nohup's SIGHUP) stays ignored.
  for (const int signal :
       {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGUSR1, SIGUSR2, SIGALRM, SIGPIPE, SIGXCPU, SIGVTALRM, SIGPROF}) {
    struct sigaction current {};
    if (::sigaction(signal, nullptr, &current) == 0 && current.sa_handler == SIG_DFL &&
        (current.sa_flags & SA_SIGINFO) == 0)
      ::sigaction(signal, &action, nullptr);
  }
}

AtomicFile::AtomicFile(std::filesystem::path target) : target_(std::move(target)) {
  std::filesystem::path directory = target_.parent_path();
  if (directory.empty()) directory = ".";
  std::error_code ec;
  if (!std::filesystem::is_directory(directory, ec))
    throw_input(target_, "cannot write: directory '{}' {}", directory.string(),
                std::filesystem::exists(directory, ec) ? "is not a directory" : "does not exist");
  if (std::filesystem::is_directory(target_, ec)) throw_input(target_, "cannot write: it is a directory");
  if (target_.filename().empty()) throw_input(target_, "cannot write: no file name");
  refuse_special_target(target_);

  const std::string filename = target_.filename().string();
  remove_stale_temporaries(directory, filename);
  // Same directory as the target, so the final rename never crosses file systems.
  temporary_ = directory / temporary_name(filename, ::getpid(), temporary_serial.fetch_add(1));
  slot_ = register_temporary(temporary_);
  fd_ = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd_ < 0) {
    release(slot_);
    throw_input(target_, "cannot create a file in '{}': {}", directory.string(), std::strerror(errno));
  }
  buffer_.reserve(buffer_capacity);
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  if (fd_ >= 0) ::close(fd_);
  ::unlink(temporary_.c_str());
  release(slot_);
}

void AtomicFile::append(const void* data, std::size_t size) {
  const char* bytes = static_cast<const char*>(data);
  if (buffer_.size() + size > buffer_capacity) flush();
  if (size >= buffer_capacity) {  // large blocks go straight through
    write_all(bytes, size);
    return;
  }
  buffer_.insert(buffer_.end(), bytes, bytes + size);
}

void AtomicFile::flush() {
  write_all(buffer_.data(), buffer_.size());
  buffer_.clear();
}

void AtomicFile::write_all(const char* data, std::size_t size) {
  std::size_t done = 0;
  while (done < size) {
    const ssize_t put = ::write(fd_, data + done, size - done);
    if (put < 0) {
      if (errno == EINTR) continue;
      // EFBIG: RLIMIT_FSIZE with SIGXFSZ ignored (the CLI ignores it so that this is reported).
      if (errno == EFBIG)
        throw_input(target_, "byte {}: write failed: file size limit exceeded (ulimit -f)", written_ + done);
      throw_input(target_, "byte {}: write failed: {}", written_ + done, std::strerror(errno));
    }
    done += static_cast<std::size_t>(put);
  }
  written_ += done;
}

void AtomicFile::finish() {
  if (fd_ < 0) return;
  flush();
  // Durable before it is renamed: a crash after the rename must not leave an empty file in its place.
  if (::fsync(fd_) != 0 && errno != EINVAL)
    throw_input(target_, "byte {}: syncing to disk failed: {}", written_, std::strerror(errno));
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) throw_input(target_, "byte {}: closing failed: {}", written_, std::strerror(errno));
}

void AtomicFile::commit() {
  finish();
  refuse_special_target(target_);  // again: one may have been put there while brink wrote
  if (::rename(temporary_.c_str(), target_.c_str()) != 0)
    throw_input(target_, "cannot rename the finished temporary file onto it: {}", std::strerror(errno));
  committed_ = true;
  release(slot_);
  // The rename itself is durable once the folder is synced; a file system that cannot sync folders
  // (EINVAL) has nothing to do.
  std::filesystem::path directory = target_.parent_path();
  if (directory.empty()) directory = ".";
  const int dir = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
}

}  // namespace brink::io
