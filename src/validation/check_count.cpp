#include "validation/check_count.hpp"

#include <atomic>

namespace brink {
namespace {

std::atomic<std::uint64_t> position_checks{0}, option_checks{0};

}  // namespace

std::uint64_t position_checks_made() {
  return position_checks.load(std::memory_order_relaxed);
}

std::uint64_t option_checks_made() {
  return option_checks.load(std::memory_order_relaxed);
}

void count_position_check() {
  position_checks.fetch_add(1, std::memory_order_relaxed);
}

void count_option_check() {
  option_checks.fetch_add(1, std::memory_order_relaxed);
}

}  // namespace brink
