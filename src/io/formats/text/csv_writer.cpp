// CSV output: a header line, then one line per written particle: x,y[,z], every attribute (one column
// per component, named NAME:0, NAME:1 ... as ParaView's own CSV export names them), then the labels.
// ParaView's CSV reader takes the header (Table To Points on x, y, z), and brink's text reader reads
// it back: the coordinates by their x/y/z names, every other column an attribute.
#include <charconv>
#include <string>
#include <utility>

#include "io/core/atomic_file.hpp"
#include "io/core/io_error.hpp"
#include "io/core/write_plan.hpp"
#include "io/formats.hpp"
#include "io/formats/text/text_rows.hpp"

namespace brink::io {

namespace {

// A header cell: quoted (RFC 4180) when it holds a comma, a quote or a line break.
std::string cell(const std::string& name) {
  if (name.find_first_of(",\"\r\n") == std::string::npos) return name;
  std::string quoted(1, '"');
  for (const char c : name) {
    quoted.push_back(c);
    if (c == '"') quoted.push_back('"');
  }
  quoted.push_back('"');
  return quoted;
}

// One value in its own type, shortest round-trip form for floats.
template <typename T>
void append_as(std::string& out, const Attribute& a, std::size_t index) {
  char number[40];
  out.append(number, std::to_chars(number, number + sizeof number, a.get<T>(index)).ptr);
}

void append_value(std::string& out, const Attribute& a, std::size_t index) {
  switch (a.type) {
    case AttributeType::int8:
      return append_as<std::int8_t>(out, a, index);
    case AttributeType::uint8:
      return append_as<std::uint8_t>(out, a, index);
    case AttributeType::int16:
      return append_as<std::int16_t>(out, a, index);
    case AttributeType::uint16:
      return append_as<std::uint16_t>(out, a, index);
    case AttributeType::int32:
      return append_as<std::int32_t>(out, a, index);
    case AttributeType::uint32:
      return append_as<std::uint32_t>(out, a, index);
    case AttributeType::int64:
      return append_as<std::int64_t>(out, a, index);
    case AttributeType::uint64:
      return append_as<std::uint64_t>(out, a, index);
    case AttributeType::float32:
      return append_as<float>(out, a, index);
    case AttributeType::float64:
      return append_as<double>(out, a, index);
  }
}

}  // namespace

void write_csv(AtomicFile& out, const WritePlan& plan) {
  const ParticleData& data = *plan.data;
  const std::size_t dim = static_cast<std::size_t>(data.dim);
  std::string chunk = dim == 3 ? "x,y,z" : "x,y";
  const auto column = [&chunk](const std::string& name) {
    chunk.push_back(',');
    chunk.append(cell(name));
  };
  for (const PlannedAttribute& p : plan.attributes) {
    if (p.attribute->components == 1) {
      column(p.name);
      continue;
    }
    for (int k = 0; k < p.attribute->components; ++k) column(p.name + ':' + std::to_string(k));
  }
  for (const auto& label : plan.labels) column(std::string(label.name));
  chunk += '\n';
  write_lines(out, plan, 64, std::move(chunk), [&](std::string& line, std::size_t row) {
    append_coordinates(line, data, row, ',');
    for (const PlannedAttribute& p : plan.attributes) {
      const auto components = static_cast<std::size_t>(p.attribute->components);
      for (std::size_t k = 0; k < components; ++k) {
        line.push_back(',');
        append_value(line, *p.attribute, row * components + k);
      }
    }
    append_labels(line, plan, row, ',');
  });
}

}  // namespace brink::io
