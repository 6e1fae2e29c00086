#include "io/core/compressed_input.hpp"

#include <algorithm>
#include <cctype>

#include "brink/formats.hpp"
#include "io/core/io_error.hpp"

namespace brink::io {

namespace {

// How many inflated bytes each reader's head check looks at.
std::size_t head_size(const std::string& format) {
  if (format == "ply") return 4;      // "ply" and its line end
  if (format == "vtk") return 22;     // "# vtk DataFile Version"
  if (format == "vtkxml") return 64;  // an optional BOM and blanks, then '<'
  if (format == "text") return 4096;  // a line or two
  return 0;                           // raw3f: any bytes are floats
}

void check_head(const std::filesystem::path& path, const std::string& format, std::string_view head) {
  const auto nul = head.find('\0');
  if (format == "text" && nul != std::string_view::npos)
    throw_input(path, "inflated byte {}: a NUL byte: not a text file", nul);
  if (format == "ply" && !(head.starts_with("ply") && std::isspace(static_cast<unsigned char>(head[3]))))
    throw_input(path, "inflated byte 0: not a PLY file (no 'ply' magic)");
  if (format == "vtk") {
    std::string lower(head);
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (!lower.starts_with("# vtk datafile version"))
      throw_input(path, "inflated byte 0: not a legacy VTK file (no '# vtk DataFile Version' line)");
  }
  if (format == "vtkxml") {
    std::size_t at = head.starts_with("\xEF\xBB\xBF") ? 3 : 0;
    while (at < head.size() && std::isspace(static_cast<unsigned char>(head[at]))) ++at;
    if (at < head.size() && head[at] != '<')
      throw_input(path, "inflated byte {}: not an XML file (no '<' before it)", at);
  }
}

}  // namespace

std::optional<Inflated> inflate_input(const std::filesystem::path& path, const std::string& format,
                                      std::string_view bytes) {
  const bool named = gzip_format_of(path) != nullptr;
  const bool magic = is_gzip(bytes);
  if (named && !magic)
    throw_input(path, "a {} name, but not gzip-compressed (no 1f 8b magic at byte 0)", kGzipSuffix);
  if (!magic || (!named && format == "raw3f") || format == "bgeo" || format == "npz") return std::nullopt;
  const std::size_t head = head_size(format);
  return gunzip(path, bytes, head, [&](std::string_view first) { check_head(path, format, first); });
}

}  // namespace brink::io
