#include "mpi/particle_records.hpp"

#include <cstring>

#include "brink/error.hpp"
#include "mpi/collective.hpp"

namespace brink::mpi {
namespace {

// The layout as bytes, to broadcast and compare: dim, time, then per column name, type, components
// and role.
std::string encode(const RecordLayout& layout) {
  std::string s;
  const auto put = [&](const void* p, std::size_t n) { s.append(static_cast<const char*>(p), n); };
  put(&layout.dim, sizeof layout.dim);
  const char has_time = layout.time ? 1 : 0;
  const double time = layout.time.value_or(0.0);
  put(&has_time, 1);
  put(&time, sizeof time);
  for (const io::Attribute& c : layout.columns) {
    const std::size_t length = c.name.size();
    put(&length, sizeof length);
    s += c.name;
    put(&c.type, sizeof c.type);
    put(&c.components, sizeof c.components);
    put(&c.role, sizeof c.role);
  }
  return s;
}

RecordLayout decode(const std::string& s) {
  RecordLayout layout;
  std::size_t at = 0;
  const auto get = [&](void* p, std::size_t n) {
    if (s.size() - at < n) throw InternalError("mpi: a truncated record layout");
    std::memcpy(p, s.data() + at, n);
    at += n;
  };
  get(&layout.dim, sizeof layout.dim);
  char has_time = 0;
  double time = 0.0;
  get(&has_time, 1);
  get(&time, sizeof time);
  if (has_time) layout.time = time;
  while (at < s.size()) {
    io::Attribute& c = layout.columns.emplace_back();
    std::size_t length = 0;
    get(&length, sizeof length);
    c.name.resize(length);
    get(c.name.data(), length);
    get(&c.type, sizeof c.type);
    get(&c.components, sizeof c.components);
    get(&c.role, sizeof c.role);
    layout.bytes += c.value_bytes();
  }
  return layout;
}

}  // namespace

RecordLayout layout_of(const io::ParticleData& data) {
  RecordLayout layout;
  layout.dim = data.dim;
  layout.time = data.time;
  if (!data.attributes) return layout;
  for (const io::Attribute& a : data.attributes->items) {
    io::Attribute& c = layout.columns.emplace_back();
    c.name = a.name;
    c.type = a.type;
    c.components = a.components;
    c.role = a.role;
    layout.bytes += a.value_bytes();
  }
  return layout;
}

RecordLayout agree_layout(MPI_Comm comm, const io::ParticleData& data, const std::string& file) {
  const int size = size_of(comm);
  int speaker = data.size() > 0 ? rank_of(comm) : size;
  MPI_Allreduce(MPI_IN_PLACE, &speaker, 1, MPI_INT, MPI_MIN, comm);
  if (speaker == size) throw InternalError("mpi: no rank holds particles");
  std::string mine = encode(layout_of(data));
  const std::string chosen = broadcast(comm, mine, speaker);
  agree(comm, [&] {
    // The time may differ between pieces; the first piece's is the frame's, as the serial reader has it.
    if (data.size() == 0) return;
    RecordLayout a = decode(mine), b = decode(chosen);
    a.time = b.time;
    if (encode(a) != encode(b))
      throw InputError(file + ": " +
                       (a.dim != b.dim ? "the pieces have different dimensions"
                                       : "the pieces have different point arrays"));
  });
  return decode(chosen);
}

std::vector<std::byte> pack_records(const io::ParticleData& data, const RecordLayout& layout,
                                    std::size_t begin, std::size_t end) {
  std::vector<std::byte> records((end - begin) * layout.bytes);
  if (layout.bytes == 0 || begin == end) return records;
  std::size_t offset = 0;
  for (const io::Attribute& a : data.attributes->items) {
    const std::size_t width = a.value_bytes();
    for (std::size_t i = begin; i < end; ++i)
      std::memcpy(records.data() + (i - begin) * layout.bytes + offset, a.bytes.data() + i * width, width);
    offset += width;
  }
  return records;
}

io::ParticleData unpack_records(const RecordLayout& layout, std::vector<double> coordinates,
                                std::span<const std::byte> records,
                                const std::vector<std::uint64_t>* input_index) {
  io::ParticleData data;
  data.dim = layout.dim;
  data.time = layout.time;
  data.coordinates = std::move(coordinates);
  const std::size_t n = data.size();
  if (layout.columns.empty() && !input_index) return data;
  auto store = std::make_shared<io::AttributeStore>();
  std::size_t offset = 0;
  for (const io::Attribute& c : layout.columns) {
    const std::size_t width = c.value_bytes();
    if (input_index && c.name == "input_index") {  // an earlier run's, replaced as set_attributes does
      offset += width;
      continue;
    }
    io::Attribute& a = store->items.emplace_back(c);
    a.bytes.resize(n * width);
    for (std::size_t i = 0; i < n; ++i)
      std::memcpy(a.bytes.data() + i * width, records.data() + i * layout.bytes + offset, width);
    offset += width;
  }
  if (input_index) {
    io::Attribute& index = store->items.emplace_back();
    index.name = "input_index";
    index.type = io::AttributeType::uint64;
    const auto bytes = std::as_bytes(std::span<const std::uint64_t>(*input_index));
    index.bytes.assign(bytes.begin(), bytes.end());
  }
  data.attributes = std::move(store);
  return data;
}

}  // namespace brink::mpi
