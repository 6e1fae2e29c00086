// The writers: a small point set with attributes and labels, all derived from the fuzz input, written in
// every format and read back. Positions must come back bit for bit; ply and vtk keep every attribute
// value (ply stores 64-bit integers as double, so values are compared as doubles); xyz keeps the labels;
// text is the labels alone, one line per written particle.
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "brink/error.hpp"
#include "brink/io.hpp"
#include "fuzz_support.hpp"
#include "io/core/attribute_store.hpp"

namespace {

using brink::io::Attribute;
using brink::io::AttributeStore;
using brink::io::AttributeType;
using brink::io::ParticleData;

// Consumes the fuzz input front to back; past its end every read is 0.
struct Bytes {
  const std::uint8_t* data;
  std::size_t size;
  std::size_t at = 0;
  std::uint8_t byte() { return at < size ? data[at++] : 0; }
  void fill(void* out, std::size_t n) {
    auto* o = static_cast<std::uint8_t*>(out);
    for (std::size_t i = 0; i < n; ++i) o[i] = byte();
  }
};

[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "round trip: %s\n", what);
  std::abort();
}

bool same(double a, double b) {
  return a == b || (std::isnan(a) && std::isnan(b));
}

const Attribute* attribute_at(const ParticleData& data, std::size_t index) {
  if (!data.attributes || index >= data.attributes->items.size()) fail("an attribute is missing");
  return &data.attributes->items[index];
}

void check_positions(const ParticleData& in, const ParticleData& back, const std::vector<std::size_t>& rows) {
  if (back.dim != in.dim || back.size() != rows.size()) fail("dimension or particle count changed");
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (int d = 0; d < in.dim; ++d) {
      const double a = in.coordinates[rows[r] * in.dim + d], b = back.coordinates[r * in.dim + d];
      if (std::memcmp(&a, &b, sizeof a) != 0 && !(a == 0 && b == 0)) fail("a position changed");
    }
}

void check_attribute(const Attribute& in, const Attribute& back, const std::vector<std::size_t>& rows) {
  if (back.components != in.components || back.count() != rows.size()) fail("an attribute's shape changed");
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (int c = 0; c < in.components; ++c)
      if (!same(in.as_double(rows[r], c), back.as_double(r, c))) fail("an attribute value changed");
}

void check_label(std::span<const std::uint8_t> label, const Attribute& back,
                 const std::vector<std::size_t>& rows) {
  if (back.components != 1 || back.count() != rows.size()) fail("a label's shape changed");
  for (std::size_t r = 0; r < rows.size(); ++r)
    if (back.as_double(r, 0) != label[rows[r]]) fail("a label value changed");
}

// BGEO holds 32-bit values: positions come back as their float32 roundings (a coordinate beyond
// float32 is refused), the labels exactly, every attribute with its components.
void check_bgeo(const std::filesystem::path& dir, const ParticleData& data,
                const std::vector<brink::io::LabelColumn>& labels, brink::io::WriteOptions write,
                brink::io::ReadOptions read, const std::vector<std::size_t>& rows) {
  bool representable = true;
  for (const double c : data.coordinates)
    representable = representable && std::fabs(c) <= static_cast<double>(std::numeric_limits<float>::max());
  for (const char* format : {"bgeo", "bgeo.gz"}) {
    write.format = format;
    read.format = "bgeo";
    const auto path = dir / (std::string("out.") + format);
    try {
      brink::io::write_particles(path, data, labels, write);
    } catch (const brink::InputError& e) {
      if (rows.empty() || !representable) continue;
      std::fprintf(stderr, "%s\n", e.what());
      fail("bgeo: the writer refused valid data");
    }
    if (rows.empty() || !representable) continue;
    ParticleData back;
    try {
      back = brink::io::read_particles(path, read);
    } catch (const brink::InputError& e) {
      std::fprintf(stderr, "%s: %s\n", format, e.what());
      fail("bgeo: a written file does not read back");
    }
    const std::size_t dim = static_cast<std::size_t>(data.dim);
    if (back.size() != rows.size()) fail("bgeo: the particle count changed");
    for (std::size_t r = 0; r < rows.size(); ++r)
      for (std::size_t k = 0; k < dim; ++k)
        if (back.coordinates[r * dim + k] !=
            static_cast<double>(static_cast<float>(data.coordinates[rows[r] * dim + k])))
          fail("bgeo: a position is not its float32 rounding");
    const std::size_t attributes = data.attributes ? data.attributes->items.size() : 0;
    if (!back.attributes || back.attributes->items.size() != attributes + labels.size())
      fail("bgeo: attributes were lost");
    for (std::size_t a = 0; a < attributes; ++a)
      if (back.attributes->items[a].components != data.attributes->items[a].components)
        fail("bgeo: an attribute's components changed");
    for (std::size_t l = 0; l < labels.size(); ++l)
      check_label(labels[l].values, back.attributes->items[attributes + l], rows);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* input, std::size_t size) {
  Bytes in{input, size};
  const std::uint8_t shape = in.byte();
  ParticleData data;
  data.dim = 2 + (shape & 1);
  const std::size_t n = 1 + in.byte() % 24;
  data.coordinates.resize(n * data.dim);
  for (double& c : data.coordinates) {
    in.fill(&c, sizeof c);
    if (!std::isfinite(c)) c = static_cast<double>(in.byte()) / 7.0;  // readers refuse NaN and inf
  }
  auto store = std::make_shared<AttributeStore>();
  const int attribute_count = (shape >> 1) % 4;
  for (int a = 0; a < attribute_count; ++a) {
    Attribute attribute;
    attribute.type = static_cast<AttributeType>(in.byte() % 10);
    static constexpr int component_choices[] = {1, 1, 2, 3, 9};
    attribute.components = component_choices[in.byte() % 5];
    attribute.role = attribute.components == 3 && (in.byte() & 1)
                         ? brink::io::AttributeRole::vectors
                         : brink::io::default_role(attribute.components);
    // Distinct single words that no reader would split or join (no digits, no underscore).
    attribute.name =
        std::string("attr") + static_cast<char>('a' + a) + static_cast<char>('a' + in.byte() % 26);
    attribute.bytes.resize(n * attribute.value_bytes());
    in.fill(attribute.bytes.data(), attribute.bytes.size());
    store->items.push_back(std::move(attribute));
  }
  if (attribute_count > 0) data.attributes = store;
  const int label_count = 1 + (shape >> 3) % 2;
  std::vector<std::vector<std::uint8_t>> label_values(label_count, std::vector<std::uint8_t>(n));
  std::vector<brink::io::LabelColumn> labels;
  for (int l = 0; l < label_count; ++l) {
    for (auto& v : label_values[l]) v = in.byte() % 3;  // 0, 1 and 2: labels are bytes, not flags
    labels.push_back({l == 0 ? "boundary" : "second", label_values[l]});
  }
  std::vector<std::uint8_t> keep;
  std::vector<std::size_t> rows;
  if (shape & 0x20) {
    keep.resize(n);
    for (auto& k : keep) k = in.byte() & 1;
  }
  for (std::size_t i = 0; i < n; ++i)
    if (keep.empty() || keep[i]) rows.push_back(i);

  brink::io::WriteOptions write;
  write.keep = keep;
  brink::io::ReadOptions read;
  read.dim = data.dim;  // a 2D xyz with labels has three or more columns; vtk stores z = 0
  const auto dir = brink_fuzz::scratch_dir();
  for (const char* format : {"ply", "vtk", "xyz"}) {
    write.format = format;
    read.format = std::strcmp(format, "xyz") == 0 ? "text" : format;
    const auto path = dir / (std::string("out.") + format);
    try {
      brink::io::write_particles(path, data, labels, write);
    } catch (const brink::InputError& e) {
      if (rows.empty()) continue;  // nothing kept: a writer may refuse
      std::fprintf(stderr, "%s\n", e.what());
      fail("a writer refused valid data");
    }
    if (rows.empty()) continue;
    ParticleData back;
    try {
      back = brink::io::read_particles(path, read);
    } catch (const brink::InputError& e) {
      std::fprintf(stderr, "%s: %s\n", format, e.what());
      fail("a written file does not read back");
    }
    check_positions(data, back, rows);
    // A 2-D xyz line is "x y 0 labels": read as 2-D, the 0 column is the first attribute.
    std::size_t next = read.format == "text" && data.dim == 2 ? 1 : 0;
    if (read.format != "text")
      for (const Attribute& attribute : store->items)
        check_attribute(attribute, *attribute_at(back, next++), rows);
    for (int l = 0; l < label_count; ++l) check_label(label_values[l], *attribute_at(back, next++), rows);
  }
  check_bgeo(dir, data, labels, write, read, rows);
  write.format = "text";
  const auto path = dir / "out.txt";
  try {
    brink::io::write_particles(path, data, labels, write);
  } catch (const brink::InputError&) {
    if (!rows.empty()) fail("text: the writer refused valid data");
    return 0;
  }
  std::ifstream text(path);
  std::string line;
  std::size_t r = 0;
  while (std::getline(text, line)) {
    if (r >= rows.size()) fail("text: more lines than particles");
    std::istringstream fields(line);
    for (int l = 0; l < label_count; ++l) {
      int value = -1;
      if (!(fields >> value) || value != label_values[l][rows[r]]) fail("text: a label changed");
    }
    ++r;
  }
  if (r != rows.size()) fail("text: fewer lines than particles");
  return 0;
}
