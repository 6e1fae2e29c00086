// ParaView collections (.pvd): a VTKFile of type Collection whose DataSet elements name one file per
// time step. brink writes one for an --output-dir run and reads one as a sequence of input frames.
#include <charconv>
#include <cmath>
#include <string>

#include "brink/io.hpp"
#include "io/core/ascii_numbers.hpp"
#include "io/core/atomic_file.hpp"
#include "io/core/file_bytes.hpp"
#include "io/core/index_names.hpp"
#include "io/core/io_error.hpp"
#include "io/core/xml_events.hpp"
#include "io/formats/vtk_xml/vtk_xml_writer.hpp"

namespace brink::io {

std::vector<CollectionEntry> read_collection(const std::filesystem::path& path) {
  const FileBytes file(path);
  if (file.size() == 0) throw_input(path, "empty file");
  std::vector<CollectionEntry> entries;
  std::size_t depth = 0;
  bool collection = false;
  auto start = [&](const XmlTag& tag) {
    ++depth;
    if (depth == 1) {
      if (tag.name != "VTKFile" || tag.attribute("type") != "Collection")
        throw_input(path, "line {}: not a .pvd collection (expected <VTKFile type=\"Collection\">)",
                    tag.line);
    } else if (depth == 2 && tag.name == "Collection") {
      collection = true;
    } else if (depth == 3 && tag.name == "DataSet") {
      const auto name = tag.attribute("file");
      if (!name || name->empty()) throw_input(path, "line {}: DataSet without a file", tag.line);
      CollectionEntry& entry = entries.emplace_back();
      entry.file = path.parent_path() / std::filesystem::path(std::string(*name));
      entry.time = static_cast<double>(entries.size() - 1);
      if (const auto step = tag.attribute("timestep")) {
        if (parse_double(*step, entry.time) != ParseStatus::ok || !std::isfinite(entry.time))
          throw_input(path, "line {}: DataSet timestep \"{}\" is not a finite number", tag.line, *step);
      }
    }
    return XmlNext::go_on;
  };
  parse_xml(path, file.view(), start, [&](const XmlTag&) { --depth; });
  if (!collection) throw_input(path, "no <Collection> element");
  if (entries.empty()) throw_input(path, "the collection lists no DataSet");
  return entries;
}

void write_collection(const std::filesystem::path& path, std::span<const CollectionEntry> entries) {
  AtomicFile out(path);
  const std::filesystem::path folder = std::filesystem::absolute(path).parent_path().lexically_normal();
  std::string s =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "  <Collection>\n";
  for (const CollectionEntry& entry : entries) {
    if (!std::isfinite(entry.time))
      throw_input(path, "time {} of {} is not finite", entry.time, entry.file.string());
    const std::filesystem::path file = std::filesystem::absolute(entry.file).lexically_normal();
    const std::filesystem::path relative = file.lexically_relative(folder);
    const bool inside = !relative.empty() && *relative.begin() != "..";
    refuse_unlistable_name(path, inside ? relative : file);
    s += fmt::format("    <DataSet timestep=\"{}\" group=\"\" part=\"0\" file=\"{}\"/>\n", entry.time,
                     xml_escape((inside ? relative : file).generic_string()));
  }
  s += "  </Collection>\n</VTKFile>\n";
  out.append(s);
  out.commit();
}

}  // namespace brink::io
