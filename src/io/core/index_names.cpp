#include "io/core/index_names.hpp"

#include <fmt/format.h>

#include <string>

#include "brink/error.hpp"

namespace brink::io {

namespace {

bool is_control(unsigned char c) {
  return c < 0x20 || c == 0x7F;
}

// `name` with each control character written \xNN, so that a message stays on one line.
std::string shown(const std::string& name) {
  std::string out;
  for (const char c : name)
    if (is_control(static_cast<unsigned char>(c)))
      out += fmt::format("\\x{:02X}", static_cast<unsigned char>(c));
    else
      out.push_back(c);
  return out;
}

}  // namespace

void refuse_unlistable_name(const std::filesystem::path& index, const std::filesystem::path& member) {
  for (const char c : member.native()) {
    const auto byte = static_cast<unsigned char>(c);
    if (!is_control(byte)) continue;
    throw InputError(fmt::format(
        "{}: cannot list '{}' in the index: its name holds the control character 0x{:02X}, which an XML "
        "index cannot carry so that it reads back; choose an output name without one",
        shown(index.string()), shown(member.string()), byte));
  }
}

}  // namespace brink::io
