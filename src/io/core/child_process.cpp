#include "io/core/child_process.hpp"

#include <signal.h>
#include <sys/mman.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <new>
#include <string>

#include "brink/error.hpp"
#include "io/core/io_error.hpp"

namespace brink::io {

namespace {

// What the child writes before its result: 0 and the result, or one of the errors and its message.
enum class Outcome : std::uint8_t { result = 0, input_error = 1, internal_error = 2, no_memory = 3 };

// The exit code of a child that could not write its result (memory for the memory file ran out).
constexpr int kCannotWrite = 3;

void write_all(int fd, const void* data, std::size_t size) {
  const auto* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::write(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) _exit(kCannotWrite);
    p += n;
    size -= static_cast<std::size_t>(n);
  }
}

void write_error(int fd, Outcome outcome, const char* message) {
  // Any part of a result written before the error goes.
  if (::ftruncate(fd, 0) != 0 || ::lseek(fd, 0, SEEK_SET) != 0) _exit(kCannotWrite);
  const auto code = static_cast<std::uint8_t>(outcome);
  const std::uint64_t length = std::strlen(message);
  write_all(fd, &code, 1);
  write_all(fd, &length, sizeof length);
  write_all(fd, message, length);
}

// Writes the exception being handled.
void report(int fd) {
  try {
    throw;
  } catch (const InputError& e) {
    write_error(fd, Outcome::input_error, e.what());
  } catch (const InternalError& e) {
    write_error(fd, Outcome::internal_error, e.what());
  } catch (const std::bad_alloc&) {
    write_error(fd, Outcome::no_memory, "");
  } catch (const std::exception& e) {
    write_error(fd, Outcome::internal_error, e.what());
  } catch (...) {
    write_error(fd, Outcome::internal_error, "an unknown exception");
  }
}

[[noreturn]] void child(int fd, const std::function<void(ChildOutput&)>& work) {
  // _exit, never exit: the parent's atexit handlers and static destructors (libhdf5's H5close among
  // them) are not the child's to run.
  // A crash ends the child with its signal, for the parent to name: not a sanitizer's or a debugger's
  // handler, which the parent's process may have installed, reporting it first.
  for (const int signal : {SIGSEGV, SIGBUS, SIGFPE, SIGILL}) ::signal(signal, SIG_DFL);
  ChildOutput out(fd);
  try {
    work(out);
    if (!out.started()) out.write(nullptr, 0);  // an empty result
  } catch (...) {
    report(fd);
  }
  _exit(0);
}

// Closes a descriptor on every exit path.
struct Descriptor {
  int fd = -1;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

// Waits for the child; kills it first when the parent leaves early (an exception while waiting).
struct Reaper {
  pid_t pid;
  bool done = false;
  int wait() {
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    done = true;
    return status;
  }
  ~Reaper() {
    if (!done) {
      ::kill(pid, SIGKILL);
      wait();
    }
  }
};

}  // namespace

void ChildOutput::write(const void* data, std::size_t size) {
  if (!started_) {
    const auto code = static_cast<std::uint8_t>(Outcome::result);
    write_all(fd_, &code, 1);
    started_ = true;
  }
  write_all(fd_, data, size);
}

void ChildInput::read(void* data, std::size_t size) {
  auto* p = static_cast<char*>(data);
  while (size > 0) {
    const ssize_t n = ::read(fd_, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw_internal(path_, "reading the reader's result: {}", std::strerror(errno));
    if (n == 0) throw_internal(path_, "the reader's result ends early");
    p += n;
    size -= static_cast<std::size_t>(n);
  }
}

bool child_processes_enabled() {
  return std::getenv("BRINK_IN_PROCESS") == nullptr;
}

void run_in_child(const std::filesystem::path& path, const char* library,
                  const std::function<void(ChildOutput&)>& work,
                  const std::function<void(ChildInput&)>& receive) {
  const Descriptor result{::memfd_create("brink-reader", MFD_CLOEXEC)};
  if (result.fd < 0)
    throw_internal(path, "cannot make a memory file for the reader: {}", std::strerror(errno));
  Reaper reaper{::fork()};
  if (reaper.pid < 0) {
    reaper.done = true;
    throw_internal(path, "cannot start the reader's process: {}", std::strerror(errno));
  }
  if (reaper.pid == 0) child(result.fd, work);
  const int status = reaper.wait();
  if (WIFSIGNALED(status))
    throw_input(path, "{} crashed reading it ({}): a damaged file", library, ::strsignal(WTERMSIG(status)));
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw_internal(path, "the reader's process failed (exit {}): out of memory?", WEXITSTATUS(status));
  if (::lseek(result.fd, 0, SEEK_SET) != 0)
    throw_internal(path, "reading the reader's result: {}", std::strerror(errno));
  ChildInput in(result.fd, path);
  std::uint8_t code = 0;
  in.read(&code, 1);
  if (code == static_cast<std::uint8_t>(Outcome::result)) return receive(in);
  std::uint64_t length = 0;
  in.read(&length, sizeof length);
  std::string message(length, '\0');
  in.read(message.data(), length);
  if (code == static_cast<std::uint8_t>(Outcome::input_error)) throw InputError(message);
  if (code == static_cast<std::uint8_t>(Outcome::no_memory)) throw std::bad_alloc();
  throw InternalError(message);
}

}  // namespace brink::io
