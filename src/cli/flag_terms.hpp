// Library messages in the CLI's terms: the library names its options as Python does (`columns`,
// "reconstruct: vertex_normals ..."), and the user of the command line reads the flags they typed.
#pragma once

#include <string>

namespace brink::cli {

// "reconstruct: vertex_normals is for 3D meshes" -> "--normals is for 3D meshes" (the reconstruct
// table's flag), and every option named in backquotes, "`drop_z`" -> "--drop-z"; other text as it is.
// Applying it twice changes nothing.
std::string in_flag_terms(const std::string& message);

}  // namespace brink::cli
