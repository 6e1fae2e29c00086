// Test hooks: how many times this process checked positions (check_points(), brink/points.hpp) and
// validated a method's options (validate(), option_ranges.hpp), so that a test can see that one frame
// is checked once however many stages it runs.
#pragma once

#include <cstdint>

namespace brink {

std::uint64_t position_checks_made();
std::uint64_t option_checks_made();

// What check_points() and validate() call first.
void count_position_check();
void count_option_check();

}  // namespace brink
