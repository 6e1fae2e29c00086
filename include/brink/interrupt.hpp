// Implemented in src/validation/ (interrupt.cpp).
// Stopping a long call from outside (Ctrl-C in Python). The caller installs a poll for its thread;
// the library's long loops (HPR's viewpoints and visibility, the exact method's cells) call it from
// that thread about every 50 ms between chunks of work, and stop with brink::Interrupted, leaving no
// partial result, when it says so.
#pragma once

#include "brink/error.hpp"

namespace brink {

// Thrown by a call whose caller's poll asked it to stop; what() names the stage ("hpr: interrupted").
class Interrupted : public Error {
 public:
  using Error::Error;
};

// While alive, calls made from the constructing thread poll `poll(context)`; true stops them. The
// poll runs on that thread only (so it may take a lock the caller released, as Python's GIL), never
// on the library's worker threads. Scopes nest: the destructor restores the one before.
class InterruptScope {
 public:
  using Poll = bool (*)(void* context);
  InterruptScope(Poll poll, void* context);
  ~InterruptScope();
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;

 private:
  Poll previous_poll_;
  void* previous_context_;
};

}  // namespace brink
