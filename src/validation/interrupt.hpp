// The library's side of brink/interrupt.hpp: a long loop makes one InterruptCheck on the calling
// thread, asks requested() once per chunk of work from any thread of its team, and calls
// throw_if_requested() after the loop.
#pragma once

#include <atomic>
#include <chrono>
#include <string_view>
#include <thread>

#include "brink/interrupt.hpp"

namespace brink {

class InterruptCheck {
 public:
  InterruptCheck();  // takes the calling thread's poll (none: requested() is always false)

  // True once the caller's poll said stop. The constructing thread polls, at most every 50 ms; the
  // other threads only read the answer.
  bool requested() {
    if (poll_ != nullptr && std::this_thread::get_id() == owner_) poll_now();
    return stop_.load(std::memory_order_relaxed);
  }
  // Whether the caller installed a poll at all (Python does; the CLI stops by its signal handlers).
  bool polled() const { return poll_ != nullptr; }
  // Throws Interrupted("STAGE: interrupted") when requested() said so.
  void throw_if_requested(std::string_view stage) const;

 private:
  void poll_now();

  InterruptScope::Poll poll_;
  void* context_;
  std::thread::id owner_;
  std::chrono::steady_clock::time_point next_;
  std::atomic<bool> stop_{false};
};

}  // namespace brink
