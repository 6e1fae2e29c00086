// A path's extension in lower case (".PVD" -> ".pvd"), as the CLI compares them: the format table's
// (brink/formats.hpp), so the CLI and the library agree on case and on ".bgeo.gz".
#pragma once

#include "brink/formats.hpp"

namespace brink::cli {

using io::lower_extension;

}  // namespace brink::cli
