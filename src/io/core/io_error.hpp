// Error helpers: every I/O message starts with the file it is about, then the place, then the problem.
#pragma once

#include <fmt/format.h>

#include <filesystem>
#include <string>

#include "brink/error.hpp"

namespace brink::io {

template <typename... Args>
[[noreturn]] void throw_input(const std::filesystem::path& file, fmt::format_string<Args...> format,
                              Args&&... args) {
  throw InputError(file.string() + ": " + fmt::format(format, std::forward<Args>(args)...));
}

template <typename... Args>
[[noreturn]] void throw_internal(const std::filesystem::path& file, fmt::format_string<Args...> format,
                                 Args&&... args) {
  throw InternalError(file.string() + ": " + fmt::format(format, std::forward<Args>(args)...));
}

}  // namespace brink::io
