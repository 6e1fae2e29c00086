// The subcommands of the brink tool. Each registers its options on the app and runs when chosen.
#pragma once

#include <CLI/CLI.hpp>

namespace brink::cli {

// Exit codes of the tool: 0 success, 1 bad input or usage, 2 internal error.
inline constexpr int exit_ok = 0;
inline constexpr int exit_bad_input = 1;
inline constexpr int exit_internal = 2;

void register_detect(CLI::App& app);
void register_eval(CLI::App& app);
void register_compare(CLI::App& app);
void register_reconstruct(CLI::App& app);

}  // namespace brink::cli
