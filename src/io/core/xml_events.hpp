// A thin layer over expat for the VTK XML formats: start and end tags with their byte offsets, and a
// way to stop at a tag (VTK's raw appended data after <AppendedData> is not XML, so the parser must
// never see it).
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string_view>

namespace brink::io {

struct XmlTag {
  std::string_view name;
  const char** attributes = nullptr;  // expat's name, value, name, value, ..., null
  std::size_t begin = 0;              // byte offset of its '<'
  std::size_t end = 0;                // byte offset just past its '>'
  unsigned long line = 0;

  std::optional<std::string_view> attribute(std::string_view key) const;
};

enum class XmlNext { go_on, stop };

// Parses `bytes` with expat, calling `on_start` for each start tag (and for an empty-element tag)
// and `on_end` for each end tag, in document order. Returns the tag at which `on_start` asked to stop,
// or nothing when the document was parsed to its end. Throws InputError naming `path`, the line,
// the column and the byte offset for malformed XML, a truncated document, and any DOCTYPE (VTK
// files have none; refusing them keeps entity expansion out).
std::optional<XmlTag> parse_xml(const std::filesystem::path& path, std::string_view bytes,
                                const std::function<XmlNext(const XmlTag&)>& on_start,
                                const std::function<void(const XmlTag&)>& on_end);

}  // namespace brink::io
