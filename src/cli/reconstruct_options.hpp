// reconstruct's flags, made from the library's table of named options (brink/reconstruct.hpp): what a
// user typed is kept as text until the frame's rho is known, then set by name.
#pragma once

#include <CLI/CLI.hpp>
#include <map>
#include <string>

#include "brink/reconstruct.hpp"

namespace brink::cli {

struct ReconstructFlags {
  std::map<std::string, std::string> values;  // by parameter name, only those given
  std::map<std::string, bool> switches;       // flag parameters (--normals)
};

// Adds one flag per table row (all but threads, which add_common_options gives), each checked by
// its kind and range as CLI11 parses it, so a bad value is named by its flag.
void add_reconstruct_flags(CLI::App* cmd, ReconstructFlags& flags);

// The options a frame gets: rho, threads and the detector, then every flag given, by name.
ReconstructOptions reconstruct_options(const ReconstructFlags& flags, double rho, int threads,
                                       const MethodOptions& detector);

// --normals or --curve-field ...: the flag a table parameter is given by, for messages.
std::string flag_of(const std::string& name);

}  // namespace brink::cli
