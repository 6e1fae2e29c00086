// gzip-compressed particle files (NAME.EXT.gz for the formats whose row says `gzip`): inflated whole
// before the format's reader parses them, bounded as .bgeo.gz is: each format's head is checked on
// the first inflated bytes before any more is inflated, so a bomb of zeros fails after a few KiB, and
// no stream may inflate past this machine's memory (io/gzip.hpp).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "io/core/gzip.hpp"

namespace brink::io {

// The inflated bytes when `bytes` (the file or standard input) are to be read inflated: a name
// ending in .gz, or gzip's magic at the start of a text-headed format (text, PLY, VTK, VTK XML;
// raw3f's floats may begin with the magic). nullopt when they are read as they are. Throws
// InputError naming `path` for a .gz name without gzip's magic, a damaged, truncated or bomb stream,
// or an inflated head that is not the format's.
std::optional<Inflated> inflate_input(const std::filesystem::path& path, const std::string& format,
                                      std::string_view bytes);

}  // namespace brink::io
