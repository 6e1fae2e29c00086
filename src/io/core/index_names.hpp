// The names a .pvtu or .pvd index may list. XML 1.0 cannot carry control characters in an attribute
// (a newline there reads back as a space, most others not at all), and a listed name written as
// "%0A" named a file that does not exist: brink refuses such names rather than write an index it
// cannot read back.
#pragma once

#include <filesystem>

namespace brink::io {

// Throws InputError naming `index` and `member` (its control characters shown as \xNN) when the
// path `member` holds a byte below 0x20 or 0x7F.
void refuse_unlistable_name(const std::filesystem::path& index, const std::filesystem::path& member);

}  // namespace brink::io
