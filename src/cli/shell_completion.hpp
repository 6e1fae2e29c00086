// Shell completion scripts and the man page's command sections, generated from the CLI11 app itself
// (its subcommands and their options), so they cannot drift from the parser. `brink --generate
// bash|zsh|man-sections` prints them; the build writes them with it and `cmake --install` installs
// them (src/cli/CMakeLists.txt).
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace brink::cli {

// bash: a completion function for `complete -F` (subcommands, each one's options, the method and
// format names after --method / --format, files elsewhere).
std::string bash_completion(const CLI::App& app);
// zsh: a #compdef function using _arguments, one spec per option with its description.
std::string zsh_completion(const CLI::App& app);
// help2man --include text: one section per subcommand holding its --help, in roff.
std::string man_sections(const CLI::App& app);

// Adds the hidden --generate option to the main app; it prints the text and ends the run (exit 0).
void add_generate_option(CLI::App& app);

}  // namespace brink::cli
