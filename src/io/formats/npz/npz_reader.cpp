// numpy .npz input: a zip of .npy arrays, read with libzip (zip64 extra fields, which numpy always
// writes, data descriptors and CRC checks are its job). Two layouts:
//  - PySPH's dump (pysph.solver.utils.dump to .npz, plain or compressed): particles.npy (version 2) or
//    arrays.npy (version 1) hold a pickled dict {array name: {'arrays': {property: ndarray}, ...}} and
//    solver_data.npy a dict with the time 't';
//  - one array per property, as np.savez(path, x=..., y=..., rho=...) writes: x.npy, y.npy [, z.npy]
//    and any other array with one value (or one row) per particle; a 0-d t.npy is the time.
#include <unistd.h>
#include <zip.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "io/core/ascii_numbers.hpp"
#include "io/core/attribute_store.hpp"
#include "io/core/huge_pages.hpp"
#include "io/core/io_error.hpp"
#include "io/formats.hpp"
#include "io/formats/npz/npy_format.hpp"
#include "io/formats/npz/pickle_reader.hpp"

namespace brink::io {

namespace {

// One inflated entry, in a buffer that is neither zero-filled nor faulted in 4 KiB pages: on some
// virtual machines those two took most of reading an 84 MB dump.
struct Entry {
  HugeBuffer data;
  std::size_t size = 0;
  std::string_view view() const { return {data.get(), size}; }
};

// A zip archive over the file's bytes, closed on every exit path.
class Archive {
 public:
  Archive(const std::filesystem::path& path, std::string_view bytes) : path_(path) {
    zip_error_t error;
    zip_error_init(&error);
    zip_source_t* source = zip_source_buffer_create(bytes.data(), bytes.size(), 0, &error);
    if (source == nullptr) fail(error);
    archive_ = zip_open_from_source(source, ZIP_RDONLY | ZIP_CHECKCONS, &error);
    if (archive_ == nullptr) {
      zip_source_free(source);
      fail(error);
    }
    zip_error_fini(&error);
  }
  ~Archive() {
    if (archive_ != nullptr) zip_discard(archive_);
  }
  Archive(const Archive&) = delete;
  Archive& operator=(const Archive&) = delete;

  std::vector<std::string> names() const {
    std::vector<std::string> all;
    const zip_int64_t count = zip_get_num_entries(archive_, 0);
    for (zip_int64_t i = 0; i < count; ++i) {
      const char* name = zip_get_name(archive_, static_cast<zip_uint64_t>(i), 0);
      if (name != nullptr) all.emplace_back(name);
    }
    return all;
  }
  bool has(const std::string& name) const { return zip_name_locate(archive_, name.c_str(), 0) >= 0; }

  // The whole inflated entry. Its declared size is checked against what deflate can reach from the
  // stored bytes and against memory before anything is allocated.
  Entry read(const std::string& name) const {
    const zip_int64_t index = zip_name_locate(archive_, name.c_str(), 0);
    if (index < 0) throw_input(path_, "{}: no such entry in the archive", name);
    zip_stat_t stat;
    zip_stat_init(&stat);
    if (zip_stat_index(archive_, static_cast<zip_uint64_t>(index), 0, &stat) != 0 ||
        (stat.valid & (ZIP_STAT_SIZE | ZIP_STAT_COMP_SIZE)) != (ZIP_STAT_SIZE | ZIP_STAT_COMP_SIZE))
      throw_input(path_, "{}: cannot read the entry's sizes: {}", name, zip_strerror(archive_));
    constexpr double kMostCompression = 1100.0;
    const double declared = static_cast<double>(stat.size);
    const double memory =
        static_cast<double>(::sysconf(_SC_PHYS_PAGES)) * static_cast<double>(::sysconf(_SC_PAGESIZE));
    if (declared > kMostCompression * static_cast<double>(stat.comp_size) + 65536.0 ||
        (memory > 0 && declared > memory))
      throw_input(path_, "{}: declares {} bytes from {} stored (damaged archive)", name, stat.size,
                  stat.comp_size);
    zip_file_t* file = zip_fopen_index(archive_, static_cast<zip_uint64_t>(index), 0);
    if (file == nullptr) throw_input(path_, "{}: cannot open the entry: {}", name, zip_strerror(archive_));
    Entry entry{allocate_huge(static_cast<std::size_t>(stat.size) + 1), static_cast<std::size_t>(stat.size)};
    std::size_t done = 0;
    while (true) {
      // Reading on to the end (one byte more than declared) makes libzip check the CRC.
      char spare = 0;
      char* to = done < entry.size ? entry.data.get() + done : &spare;
      const std::size_t want = done < entry.size ? entry.size - done : 1;
      const zip_int64_t got = zip_fread(file, to, want);
      if (got < 0) {
        const std::string why = zip_error_strerror(zip_file_get_error(file));
        zip_fclose(file);
        throw_input(path_, "{}: inflated byte {}: {}", name, done, why);
      }
      if (got == 0) break;
      if (done >= entry.size) {
        zip_fclose(file);
        throw_input(path_, "{}: holds more than the {} bytes it declares", name, entry.size);
      }
      done += static_cast<std::size_t>(got);
    }
    zip_fclose(file);
    if (done != entry.size)
      throw_input(path_, "{}: {} of the {} bytes it declares (truncated)", name, done, entry.size);
    return entry;
  }

 private:
  [[noreturn]] void fail(zip_error_t& error) {
    const std::string why = zip_error_strerror(&error);
    zip_error_fini(&error);
    throw_input(path_, "not a readable zip archive (.npz): {}", why);
  }

  const std::filesystem::path& path_;
  zip_t* archive_ = nullptr;
};

// One .npy entry's values (numeric dtypes only; nullopt for others).
std::optional<NumpyArray> npy_array(const std::filesystem::path& path, const std::string& entry,
                                    std::string_view bytes) {
  const NpyHeader header = parse_npy_header(path, entry, bytes);
  const std::optional<NumpyType> type = numpy_type(header.descr);
  if (!type) return std::nullopt;
  NumpyArray array;
  array.type = *type;
  array.shape = header.shape;
  array.fortran_order = header.fortran_order;
  const std::optional<std::size_t> count = element_count(header.shape);
  const std::size_t width = scalar_size(type->type);
  const std::size_t left = bytes.size() - header.data_offset;
  if (!count || *count > left / width || *count * width != left)
    throw_input(path,
                "{}: byte {}: {} bytes of values, the shape needs {} of {} bytes (truncated or damaged)",
                entry, header.data_offset, left, count ? std::to_string(*count) : "too many", width);
  array.data = bytes.substr(header.data_offset);
  return array;
}

// The values of `array` as `components` per particle, particle-major, host order; nullopt when its
// shape is not n or n*components values, or (n, components).
std::optional<Attribute> per_particle(const NumpyArray& array, std::size_t n, std::size_t stride) {
  std::size_t components = 0;
  if (array.shape.size() == 1 && array.shape[0] == n) components = 1;
  if (array.shape.size() == 1 && stride > 1 && array.shape[0] == n * stride) components = stride;
  if (array.shape.size() == 2 && array.shape[0] == n && array.shape[1] > 0) components = array.shape[1];
  if (components == 0 || components > 65536) return std::nullopt;
  Attribute attribute;
  attribute.type = array.type.type;
  attribute.components = static_cast<int>(components);
  attribute.role = default_role(attribute.components);
  const std::size_t width = scalar_size(attribute.type);
  resize_huge(attribute.bytes, n * components * width);
  if (array.shape.size() == 2 && array.fortran_order && components > 1) {
    // Column-major (n, k): component c of particle i is value c * n + i.
    for (std::size_t c = 0; c < components; ++c)
      for (std::size_t i = 0; i < n; ++i)
        std::memcpy(attribute.bytes.data() + (i * components + c) * width,
                    array.data.data() + (c * n + i) * width, width);
  } else {
    std::memcpy(attribute.bytes.data(), array.data.data(), attribute.bytes.size());
  }
  to_from_host(attribute.bytes.data(), n * components, width, array.type.order);
  return attribute;
}

// The property arrays of one particle set, by name in file order, plus PySPH's strides.
struct Properties {
  std::vector<std::pair<std::string, NumpyArray>> arrays;
  std::map<std::string, std::size_t> strides;
  std::string where;  // how messages name the set, e.g. "particles.npy['fluid']['arrays']"
};

const NumpyArray* find_array(const Properties& properties, std::string_view name) {
  for (const auto& [key, array] : properties.arrays)
    if (key == name) return &array;
  return nullptr;
}

ParticleData assemble(const std::filesystem::path& path, const Properties& properties,
                      const ReadOptions& options) {
  const NumpyArray* axes[3] = {find_array(properties, "x"), find_array(properties, "y"),
                               find_array(properties, "z")};
  for (int a = 0; a < 2; ++a)
    if (axes[a] == nullptr) throw_input(path, "{}: no numeric '{}' array", properties.where, "xy"[a]);
  const std::size_t n = axes[0]->count();
  for (int a = 0; a < 3; ++a) {
    if (axes[a] == nullptr) continue;
    if (axes[a]->shape.size() != 1 || !is_floating(axes[a]->type.type))
      throw_input(path, "{}: '{}' is not a 1-D floating-point array", properties.where, "xyz"[a]);
    if (axes[a]->count() != n)
      throw_input(path, "{}: '{}' has {} values, but x has {}", properties.where, "xyz"[a],
                  axes[a] -> count(), n);
  }
  if (n == 0) throw_input(path, "{}: no particles (x has 0 values)", properties.where);
  if (options.dim == 3 && axes[2] == nullptr)
    throw_input(path, "{}: no 'z' array, but 3-D particles were asked for", properties.where);

  // Coordinates straight from the stored values (any float type and byte order).
  auto coordinate = [&](int a, std::size_t i) {
    const NumpyArray& array = *axes[a];
    const std::size_t width = scalar_size(array.type.type);
    std::byte value[8];
    std::memcpy(value, array.data.data() + i * width, width);
    to_from_host(value, 1, width, array.type.order);
    return scalar_to_double(array.type.type, value);
  };
  bool flat = true;
  for (std::size_t i = 0; axes[2] != nullptr && i < n && flat; ++i) flat = coordinate(2, i) == 0.0;
  const int dim = options.dim != 0 ? options.dim : (flat ? 2 : 3);
  ParticleData data;
  data.dim = dim;
  data.source = path;
  const std::size_t d = static_cast<std::size_t>(dim);
  resize_huge(data.coordinates, n * d);
  for (std::size_t a = 0; a < d; ++a)
    for (std::size_t i = 0; i < n; ++i) {
      const double v = coordinate(static_cast<int>(a), i);
      if (!std::isfinite(v))
        throw_input(path, "{}: '{}' of particle {} is {}", properties.where, "xyz"[a], i, v);
      data.coordinates[i * d + a] = v;
    }

  auto store = std::make_shared<AttributeStore>();
  for (const auto& [name, array] : properties.arrays) {
    if (name == "x" || name == "y" || name == "z") continue;
    const auto stride = properties.strides.find(name);
    std::optional<Attribute> attribute =
        per_particle(array, n, stride == properties.strides.end() ? 1 : stride->second);
    if (!attribute) continue;  // per-set data, not one value per particle
    attribute->name = name;
    store->items.push_back(std::move(*attribute));
  }
  if (!store->items.empty()) data.attributes = std::move(store);
  return data;
}

// The strides of the arrays found, from PySPH's 'properties' dict (a key's first entry, as find()
// takes it). Only the arrays' names are kept: a dict of 300K property keys, all kept, cost 24 MB.
void add_strides(const pickle::Pickle& p, pickle::Ref described, Properties& properties) {
  if (p[described].kind != pickle::Kind::dict) return;
  std::unordered_map<std::string_view, bool> seen;  // an array's name -> whether its key was met
  for (const auto& [name, array] : properties.arrays) seen.emplace(name, false);
  const std::span<const pickle::Ref> items = p.items(described);
  for (std::size_t i = 0; i + 1 < items.size(); i += 2) {
    const pickle::Value& key = p[items[i]];
    if (key.kind != pickle::Kind::text && key.kind != pickle::Kind::bytes) continue;
    const auto wanted = seen.find(key.text);
    if (wanted == seen.end() || wanted->second) continue;
    wanted->second = true;
    const auto info = p.find(items[i + 1], "stride");
    const auto stride = info ? p.number(*info) : std::nullopt;
    if (stride && *stride >= 1 && *stride <= 65536)
      properties.strides[std::string(key.text)] = static_cast<std::size_t>(*stride);
  }
}

// A pickled 0-d object array holds its one object; other pickles are the object itself.
pickle::Ref unwrap(const pickle::Pickle& p, pickle::Ref ref) {
  const pickle::Value& v = p[ref];
  if (v.kind == pickle::Kind::ndarray && p.items(ref).size() == 1) return p.items(ref)[0];
  return ref;
}

std::string joined(const std::vector<std::string_view>& names) {
  std::string all;
  for (std::string_view name : names) all += (all.empty() ? "" : ", ") + std::string(name);
  return all.empty() ? "none" : all;
}

std::optional<double> pysph_time(const std::filesystem::path& path, const Archive& archive) {
  if (!archive.has("solver_data.npy")) return std::nullopt;
  const Entry entry = archive.read("solver_data.npy");
  const std::string_view bytes = entry.view();
  const NpyHeader header = parse_npy_header(path, "solver_data.npy", bytes);
  if (header.descr != "|O") return std::nullopt;
  const pickle::Pickle p(path, "solver_data.npy", bytes.substr(header.data_offset));
  const std::optional<pickle::Ref> t = p.find(unwrap(p, p.root()), "t");
  return t ? p.number(*t) : std::nullopt;
}

ParticleData read_pysph(const std::filesystem::path& path, const Archive& archive, const std::string& entry,
                        const ReadOptions& options) {
  const Entry contents = archive.read(entry);
  const std::string_view bytes = contents.view();
  const NpyHeader header = parse_npy_header(path, entry, bytes);
  if (header.descr != "|O")
    throw_input(path, "{}: expected a pickled object array (dtype '|O'), got '{}'", entry, header.descr);
  const pickle::Pickle p(path, entry, bytes.substr(header.data_offset));
  const pickle::Ref sets = unwrap(p, p.root());
  if (p[sets].kind != pickle::Kind::dict)
    throw_input(path, "{}: does not hold a dict of particle arrays", entry);
  const std::optional<pickle::Ref> set = p.find(sets, options.array);
  if (!set)
    throw_input(path, "{}['{}']: no such particle array (the file has: {})", entry, options.array,
                joined(p.keys(sets)));
  Properties properties;
  // Version 2 (particles.npy): {'arrays': {...}, 'properties': {name: {'stride': k, ...}}, ...}; version 1
  // (arrays.npy): the property dict itself.
  pickle::Ref arrays = *set;
  std::optional<pickle::Ref> described;  // PySPH's 'properties', with the strides
  properties.where = entry + "['" + options.array + "']";
  if (entry == "particles.npy") {
    const std::optional<pickle::Ref> found = p.find(*set, "arrays");
    if (!found) throw_input(path, "{}: no 'arrays'", properties.where);
    arrays = *found;
    properties.where += "['arrays']";
    described = p.find(*set, "properties");
  }
  if (p[arrays].kind != pickle::Kind::dict) throw_input(path, "{}: is not a dict", properties.where);
  // Keys aliasing one array (the pickle's memo lets 4,000 keys name one 1 MB array) are refused: each
  // would become a copy of its own, 4 GB from a 1 MB file.
  std::unordered_map<const char*, std::string_view> owner;  // first byte of an array's values -> its key
  for (const auto& [name, value] : p.entries(arrays)) {
    const auto array = p.array(value);
    if (!array) continue;
    if (!array->data.empty()) {
      const auto [first, fresh] = owner.emplace(array->data.data(), name);
      if (!fresh)
        throw_input(path,
                    "{}: '{}' is the same array as '{}' (aliased keys in the pickle; each property needs "
                    "values of its own)",
                    properties.where, name, first->second);
    }
    properties.arrays.emplace_back(std::string(name), *array);
  }
  if (described) add_strides(p, *described, properties);
  ParticleData data = assemble(path, properties, options);
  data.time = pysph_time(path, archive);
  return data;
}

ParticleData read_plain(const std::filesystem::path& path, const Archive& archive,
                        const ReadOptions& options) {
  std::vector<Entry> contents;  // keeps the entries' bytes alive while the views are used
  Properties properties;
  properties.where = "the archive";
  std::optional<double> time;
  const std::vector<std::string> names = archive.names();
  for (const std::string& entry : names) {
    if (entry.size() <= 4 || entry.substr(entry.size() - 4) != ".npy") continue;
    const std::string_view bytes = contents.emplace_back(archive.read(entry)).view();
    const std::optional<NumpyArray> array = npy_array(path, entry, bytes);
    if (!array) continue;  // strings, objects and the like
    const std::string name = entry.substr(0, entry.size() - 4);
    if (name == "t" && array->shape.empty()) {
      std::byte value[8];
      std::memcpy(value, array->data.data(), scalar_size(array->type.type));
      to_from_host(value, 1, scalar_size(array->type.type), array->type.order);
      time = scalar_to_double(array->type.type, value);
      continue;
    }
    properties.arrays.emplace_back(name, *array);
  }
  ParticleData data = assemble(path, properties, options);
  data.time = time;
  return data;
}

}  // namespace

ParticleData read_npz(const std::filesystem::path& path, std::string_view bytes, const ReadOptions& options) {
  const Archive archive(path, bytes);
  if (archive.has("particles.npy")) return read_pysph(path, archive, "particles.npy", options);
  if (archive.has("arrays.npy")) return read_pysph(path, archive, "arrays.npy", options);
  if (archive.has("x.npy")) return read_plain(path, archive, options);
  std::vector<std::string_view> names;
  const std::vector<std::string> all = archive.names();
  for (const std::string& name : all) names.push_back(name);
  throw_input(path,
              "neither particles.npy (a PySPH dump) nor x.npy (one array per property); the archive has: {}",
              joined(names));
}

}  // namespace brink::io
