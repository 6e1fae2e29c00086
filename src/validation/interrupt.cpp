#include "validation/interrupt.hpp"

#include <string>

namespace brink {

namespace {

// The poll of this thread's innermost InterruptScope.
thread_local InterruptScope::Poll current_poll = nullptr;
thread_local void* current_context = nullptr;

constexpr std::chrono::milliseconds kPollEvery{50};

}  // namespace

InterruptScope::InterruptScope(Poll poll, void* context)
    : previous_poll_(current_poll), previous_context_(current_context) {
  current_poll = poll;
  current_context = context;
}

InterruptScope::~InterruptScope() {
  current_poll = previous_poll_;
  current_context = previous_context_;
}

InterruptCheck::InterruptCheck()
    : poll_(current_poll),
      context_(current_context),
      owner_(std::this_thread::get_id()),
      next_(std::chrono::steady_clock::now()) {}

void InterruptCheck::poll_now() {
  if (stop_.load(std::memory_order_relaxed)) return;
  const auto now = std::chrono::steady_clock::now();
  if (now < next_) return;
  next_ = now + kPollEvery;
  if (poll_(context_)) stop_.store(true, std::memory_order_relaxed);
}

void InterruptCheck::throw_if_requested(std::string_view stage) const {
  if (stop_.load(std::memory_order_relaxed)) throw Interrupted(std::string(stage) + ": interrupted");
}

}  // namespace brink
