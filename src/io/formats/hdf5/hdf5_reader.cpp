// PySPH HDF5 output: /particles/<array>/arrays/{x,y,z} are the positions (floating point) and every
// other 1-D numeric dataset of that group with one value per particle is kept as an attribute.
#include <fcntl.h>
#include <hdf5.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <memory>
#include <new>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "io/core/attribute_store.hpp"
#include "io/core/child_process.hpp"
#include "io/core/file_bytes.hpp"
#include "io/core/huge_pages.hpp"
#include "io/core/io_error.hpp"
#include "io/core/particle_pipe.hpp"
#include "io/formats.hpp"
#include "io/formats/hdf5/hdf5_superblock.hpp"
#include "io/partial_read.hpp"

namespace brink::io {

namespace {

// libhdf5 reports only that it failed: out of file descriptors (ulimit -n) read as "damaged or
// truncated" (issue 27). Throws naming the real cause when the file cannot be opened at all.
void refuse_unopenable(const std::filesystem::path& path, int hdf5_errno) {
  const auto refuse = [&](int error) {
    const bool descriptors = error == EMFILE || error == ENFILE;
    throw_input(path, "cannot open: {}{}", std::strerror(error), descriptors ? " (ulimit -n)" : "");
  };
  if (hdf5_errno == EMFILE || hdf5_errno == ENFILE) refuse(hdf5_errno);
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) refuse(errno);
  ::close(fd);
}

// Closes an HDF5 handle on every exit path.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  Handle(Handle&& other) noexcept : id_(other.id_), close_(other.close_) { other.id_ = -1; }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

// HDF5 prints its error stack by default; brink reports errors itself.
class QuietErrors {
 public:
  QuietErrors() {
    H5Eget_auto2(H5E_DEFAULT, &function_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~QuietErrors() { H5Eset_auto2(H5E_DEFAULT, function_, data_); }
  QuietErrors(const QuietErrors&) = delete;
  QuietErrors& operator=(const QuietErrors&) = delete;

 private:
  H5E_auto2_t function_ = nullptr;
  void* data_ = nullptr;
};

herr_t collect_name(hid_t, const char* name, const H5L_info_t*, void* names) {
  static_cast<std::vector<std::string>*>(names)->emplace_back(name);
  return 0;
}

std::vector<std::string> link_names(hid_t group) {
  std::vector<std::string> names;
  hsize_t index = 0;
  H5Literate(group, H5_INDEX_NAME, H5_ITER_INC, &index, collect_name, &names);
  return names;
}

// Where the file's addresses count from (after the user block) and where libhdf5 holds them to end.
struct AddressRange {
  std::uint64_t base = 0;
  std::uint64_t end = ~std::uint64_t{0};
};

AddressRange address_range(hid_t file) {
  AddressRange range;
  const Handle plist(H5Fget_create_plist(file), H5Pclose);
  hsize_t user_block = 0;
  if (plist.valid() && H5Pget_userblock(plist.get(), &user_block) >= 0) range.base = user_block;
  haddr_t eoa = 0;
  if (H5Fget_eoa(file, &eoa) >= 0) range.end = range.base + eoa;
  return range;
}

// The file an external link names ("" when its value cannot be read).
std::string external_file(hid_t location, const char* name, const H5L_info_t& info) {
  std::vector<char> value(info.u.val_size + 1, '\0');
  const char* file = nullptr;
  const char* object = nullptr;
  unsigned flags = 0;
  if (H5Lget_val(location, name, value.data(), value.size(), H5P_DEFAULT) < 0 ||
      H5Lunpack_elink_val(value.data(), info.u.val_size, &flags, &file, &object) < 0 || file == nullptr)
    return "";
  return file;
}

// Checks the header of the object `name` links to before libhdf5 loads it (Hdf5MetadataCheck's
// object_header() says why), and refuses an external link: libhdf5 would open whatever file it
// names (a FIFO that never answers, a file not meant to be read). Soft links and missing names are
// left to the open that follows (whose access list refuses external links on the way: link_access()).
void check_link_target(Hdf5MetadataCheck& metadata, const std::filesystem::path& path, hid_t location,
                       const char* name, const AddressRange& range, const std::string& where) {
  H5L_info_t info;
  if (H5Lexists(location, name, H5P_DEFAULT) <= 0 || H5Lget_info(location, name, &info, H5P_DEFAULT) < 0)
    return;
  if (info.type == H5L_TYPE_EXTERNAL)
    throw_input(path, "{}: an external link (to file '{}'): brink reads only the file it is given", where,
                external_file(location, name, info));
  if (info.type != H5L_TYPE_HARD) return;
  metadata.object_header(range.base + info.u.address, range.end, where);
}

// Fails the traversal of any external link, before libhdf5 opens the file it names.
herr_t refuse_external_link(const char*, const char*, const char*, const char*, unsigned*, hid_t, void*) {
  return -1;
}

// An access property list of `kind` (H5P_DATASET_ACCESS, H5P_GROUP_ACCESS) under which no external
// link is followed: a soft link can lead through one that check_link_target never saw.
hid_t link_access(const std::filesystem::path& path, hid_t kind) {
  const hid_t list = H5Pcreate(kind);
  if (list < 0 || H5Pset_elink_cb(list, refuse_external_link, nullptr) < 0) {
    if (list >= 0) H5Pclose(list);
    throw_internal(path, "cannot set up HDF5 link access");
  }
  return list;
}

// Refuses a dataset whose values live outside the file: external storage (raw data in other files,
// which could be /etc/passwd, /dev/zero or a FIFO) or a virtual dataset (its values mapped from other
// datasets, in this file or others). Checked right after the open, before anything reads the values.
void check_storage(const std::filesystem::path& path, hid_t dataset, const std::string& where) {
  const Handle create(H5Dget_create_plist(dataset), H5Pclose);
  if (!create.valid()) throw_input(path, "{}: cannot read its creation properties (damaged file)", where);
  const int external = H5Pget_external_count(create.get());
  if (external != 0) {
    char first[512] = "";
    off_t offset = 0;
    hsize_t size = 0;
    if (external > 0) H5Pget_external(create.get(), 0, sizeof first, first, &offset, &size);
    first[sizeof first - 1] = '\0';
    throw_input(path,
                "{}: its values are stored in {} external file(s) (HDF5 external storage, '{}'): "
                "brink reads only the file it is given",
                where, external < 0 ? 0 : external, first);
  }
  if (H5Pget_layout(create.get()) == H5D_VIRTUAL)
    throw_input(path,
                "{}: a virtual dataset (its values are mapped from other datasets): brink reads "
                "only datasets stored in the file",
                where);
}

struct Native {
  AttributeType type;
  hid_t memory;
};

// The brink type a dataset's values are read as; nullopt for strings, compounds and the like.
std::optional<Native> native_type(hid_t dataset) {
  const Handle type(H5Dget_type(dataset), H5Tclose);
  if (!type.valid()) return std::nullopt;
  const std::size_t size = H5Tget_size(type.get());
  switch (H5Tget_class(type.get())) {
    case H5T_FLOAT:
      if (size == 4) return Native{AttributeType::float32, H5T_NATIVE_FLOAT};
      if (size == 8) return Native{AttributeType::float64, H5T_NATIVE_DOUBLE};
      return std::nullopt;
    case H5T_INTEGER: {
      const bool is_signed = H5Tget_sign(type.get()) == H5T_SGN_2;
      switch (size) {
        case 1:
          return is_signed ? Native{AttributeType::int8, H5T_NATIVE_INT8}
                           : Native{AttributeType::uint8, H5T_NATIVE_UINT8};
        case 2:
          return is_signed ? Native{AttributeType::int16, H5T_NATIVE_INT16}
                           : Native{AttributeType::uint16, H5T_NATIVE_UINT16};
        case 4:
          return is_signed ? Native{AttributeType::int32, H5T_NATIVE_INT32}
                           : Native{AttributeType::uint32, H5T_NATIVE_UINT32};
        case 8:
          return is_signed ? Native{AttributeType::int64, H5T_NATIVE_INT64}
                           : Native{AttributeType::uint64, H5T_NATIVE_UINT64};
        default:
          return std::nullopt;
      }
    }
    default:
      return std::nullopt;
  }
}

// The length of a 1-D dataset, or nullopt for any other shape.
std::optional<std::size_t> length_1d(hid_t dataset) {
  const Handle space(H5Dget_space(dataset), H5Sclose);
  if (!space.valid() || H5Sget_simple_extent_ndims(space.get()) != 1) return std::nullopt;
  hsize_t dims[1] = {0};
  H5Sget_simple_extent_dims(space.get(), dims, nullptr);
  return static_cast<std::size_t>(dims[0]);
}

// Refuses a dataset whose declared size the file cannot back, before anything is allocated for it:
// a sparse or never-written chunked dataset can declare 10^12 values in a few kilobytes (read, it
// would be fill values), and brink would try to allocate terabytes. Compression is allowed for up
// to deflate's best ratio (about 1032:1) with room to spare; and the values must fit in memory.
void check_declared(const std::filesystem::path& path, hid_t dataset, std::size_t length, std::size_t width,
                    const std::string& where) {
  constexpr double kMostCompression = 1100.0;
  constexpr double kSlack = 65536.0;
  const double declared = static_cast<double>(length) * static_cast<double>(width);
  const double stored = static_cast<double>(H5Dget_storage_size(dataset));
  if (declared > kMostCompression * stored + kSlack)
    throw_input(path,
                "{}: declares {} values ({} bytes) but the file stores {} bytes of them (sparse or "
                "unwritten dataset)",
                where, length, declared, stored);
  const double memory =
      static_cast<double>(::sysconf(_SC_PHYS_PAGES)) * static_cast<double>(::sysconf(_SC_PAGESIZE));
  if (memory > 0 && declared > memory)
    throw_input(path, "{}: {} values need {} bytes, more than this machine's memory ({} bytes)", where,
                length, declared, memory);
}

// Particles [begin, end) of the file's, for a reader of one share (partial_read.hpp).
struct Range {
  std::size_t begin = 0, end = 0;
};

class PysphFile {
 public:
  PysphFile(const std::filesystem::path& path, const ReadOptions& options, std::optional<Range> range = {})
      : path_(path), options_(options), range_(range) {}

  // The particles (of the range, if one was given).
  ParticleData read();
  // Only the particle count and whether there is z; the first particle is read to check the datasets.
  Hdf5Shape shape();

 private:
  // The positions as read: x, y and z (z empty when absent or not wanted) and x's length in the file.
  struct Positions {
    std::vector<double> x, y, z;
    std::size_t total = 0;
    bool has_z = false;
  };
  // Opens the file after brink's own checks of its superblock (metadata_), or throws.
  Handle open_file();
  // /particles/<array>/arrays, or throws naming what is missing.
  Handle open_arrays(hid_t file);
  // probing: for shape(), whose range {0, 1} an empty file cannot give.
  Positions read_positions(hid_t arrays, bool probing);
  // Every other 1-D dataset with one value per particle, as attributes (null when there are none).
  std::shared_ptr<AttributeStore> read_attributes(hid_t arrays, std::size_t total, std::size_t n);
  std::vector<double> read_position(hid_t arrays, const std::string& name,
                                    std::optional<std::size_t> expected);
  std::string dataset_path(const std::string& name) const {
    return "/particles/" + options_.array + "/arrays/" + name;
  }

  // Reads `count` values from `dataset` as `memory` type into `out`: all of them, or the range's.
  bool read_values(hid_t dataset, hid_t memory, void* out) const;

  // Opens the dataset or group `name` of `location` after check_link_target (and, for a dataset,
  // check_storage); `where` names it in messages. Invalid handle when it cannot be opened.
  Handle open_dataset(hid_t location, const char* name, const std::string& where);
  Handle open_group(hid_t location, const char* name, const std::string& where);
  // The frame's time, from /solver_data or the root group.
  std::optional<double> solver_time(hid_t file);

  const std::filesystem::path& path_;
  const ReadOptions& options_;
  std::unique_ptr<Hdf5MetadataCheck> metadata_;  // brink's own checks, before libhdf5 reads (open_file())
  AddressRange addresses_;                     // where the file's object headers may lie (check_link_target)
  std::unique_ptr<Handle> datasets_, groups_;  // access lists that follow no external link (link_access())
  std::optional<Range> range_;
};

bool PysphFile::read_values(hid_t dataset, hid_t memory, void* out) const {
  if (!range_) return H5Dread(dataset, memory, H5S_ALL, H5S_ALL, H5P_DEFAULT, out) >= 0;
  const hsize_t start[1] = {range_->begin}, count[1] = {range_->end - range_->begin};
  const Handle file_space(H5Dget_space(dataset), H5Sclose);
  const Handle memory_space(H5Screate_simple(1, count, nullptr), H5Sclose);
  if (!file_space.valid() || !memory_space.valid() ||
      H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr) < 0)
    return false;
  return H5Dread(dataset, memory, memory_space.get(), file_space.get(), H5P_DEFAULT, out) >= 0;
}

Handle PysphFile::open_dataset(hid_t location, const char* name, const std::string& where) {
  check_link_target(*metadata_, path_, location, name, addresses_, where);
  Handle dataset(H5Dopen2(location, name, datasets_->get()), H5Dclose);
  if (dataset.valid()) check_storage(path_, dataset.get(), where);
  return dataset;
}

Handle PysphFile::open_group(hid_t location, const char* name, const std::string& where) {
  check_link_target(*metadata_, path_, location, name, addresses_, where);
  return Handle(H5Gopen2(location, name, groups_->get()), H5Gclose);
}

// PySPH's solver writes the frame's time as the attribute t of /solver_data; older files and other
// writers put it on the root group. Absent or not a number: no time.
std::optional<double> PysphFile::solver_time(hid_t file) {
  for (const char* group_name : {"/solver_data", "/"}) {
    if (std::string_view(group_name) != "/" && H5Lexists(file, group_name, H5P_DEFAULT) <= 0) continue;
    const Handle group = std::string_view(group_name) != "/"
                             ? open_group(file, group_name, group_name)
                             : Handle(H5Gopen2(file, group_name, groups_->get()), H5Gclose);
    if (!group.valid() || H5Aexists(group.get(), "t") <= 0) continue;
    const Handle attribute(H5Aopen(group.get(), "t", H5P_DEFAULT), H5Aclose);
    const Handle space(H5Aget_space(attribute.get()), H5Sclose);
    const Handle type(H5Aget_type(attribute.get()), H5Tclose);
    if (!attribute.valid() || !space.valid() || !type.valid() ||
        H5Sget_simple_extent_npoints(space.get()) != 1)
      continue;
    const H5T_class_t kind = H5Tget_class(type.get());
    if (kind != H5T_FLOAT && kind != H5T_INTEGER) continue;
    double t = 0.0;
    if (H5Aread(attribute.get(), H5T_NATIVE_DOUBLE, &t) < 0 || !std::isfinite(t)) continue;
    return t;
  }
  return std::nullopt;
}

std::vector<double> PysphFile::read_position(hid_t arrays, const std::string& name,
                                             std::optional<std::size_t> expected) {
  const std::string where = dataset_path(name);
  const Handle dataset = open_dataset(arrays, name.c_str(), where);
  if (!dataset.valid()) throw_input(path_, "{}: no such dataset", where);
  const auto native = native_type(dataset.get());
  const auto length = length_1d(dataset.get());
  if (!native || !is_floating(native->type) || !length)
    throw_input(path_, "{}: expected a 1-D floating-point dataset", where);
  if (expected && *length != *expected)
    throw_input(path_, "{}: {} values, but x has {}", where, *length, *expected);
  check_declared(path_, dataset.get(), *length, sizeof(double), where);
  if (range_ && range_->end > *length)
    throw_internal(path_, "{}: particles {}..{} asked of {}", where, range_->begin, range_->end, *length);
  std::vector<double> values;
  resize_huge(values, range_ ? range_->end - range_->begin : *length);
  if (!values.empty() && !read_values(dataset.get(), H5T_NATIVE_DOUBLE, values.data()))
    throw_input(path_, "{}: cannot read the data (damaged or truncated file)", where);
  return values;
}

Handle PysphFile::open_file() {
  std::error_code ec;
  if (!std::filesystem::exists(path_, ec)) throw_input(path_, "cannot open: No such file or directory");
  if (std::filesystem::file_size(path_, ec) == 0 && !ec) throw_input(path_, "empty file");
  errno = 0;
  if (H5Fis_hdf5(path_.c_str()) <= 0) {
    refuse_unopenable(path_, errno);
    throw_input(path_, "not an HDF5 file (or its superblock is damaged)");
  }
  metadata_ = std::make_unique<Hdf5MetadataCheck>(path_);
  metadata_->superblock();
  // Opened as a SWMR reader because that turns libhdf5's metadata accumulator off: in libhdf5 1.10.8
  // the accumulator copies from a null buffer on some damaged local heaps (a fuzz find that ended in
  // SIGSEGV). One read attempt, as without SWMR: damaged metadata is not retried 100 times.
  const Handle access(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  if (!access.valid() || H5Pset_metadata_read_attempts(access.get(), 1) < 0)
    throw_internal(path_, "cannot set up HDF5 file access");
  errno = 0;
  Handle file(H5Fopen(path_.c_str(), H5F_ACC_RDONLY | H5F_ACC_SWMR_READ, access.get()), H5Fclose);
  if (!file.valid()) {
    refuse_unopenable(path_, errno);
    throw_input(path_, "cannot open as HDF5 (damaged or truncated file)");
  }
  addresses_ = address_range(file.get());
  datasets_ = std::make_unique<Handle>(link_access(path_, H5P_DATASET_ACCESS), H5Pclose);
  groups_ = std::make_unique<Handle>(link_access(path_, H5P_GROUP_ACCESS), H5Pclose);
  return file;
}

Handle PysphFile::open_arrays(hid_t file) {
  const Handle particles = open_group(file, "/particles", "/particles");
  if (!particles.valid()) throw_input(path_, "/particles: no such group (not a PySPH output file?)");
  const std::string group_path = "/particles/" + options_.array;
  const Handle group = open_group(particles.get(), options_.array.c_str(), group_path);
  if (!group.valid()) {
    std::string found;
    for (const std::string& name : link_names(particles.get())) found += (found.empty() ? "" : ", ") + name;
    throw_input(path_, "{}: no such particle array (the file has: {})", group_path,
                found.empty() ? "none" : found);
  }
  Handle arrays = open_group(group.get(), "arrays", group_path + "/arrays");
  if (!arrays.valid()) throw_input(path_, "{}/arrays: no such group", group_path);
  return arrays;
}

PysphFile::Positions PysphFile::read_positions(hid_t arrays, bool probing) {
  // The file's particle count (x's length) checks the other datasets; a range reads fewer.
  Positions p;
  const Handle x_set = open_dataset(arrays, "x", dataset_path("x"));
  const std::optional<std::size_t> total = x_set.valid() ? length_1d(x_set.get()) : std::nullopt;
  if (probing && total == 0) throw_input(path_, "{}: no particles (0 values)", dataset_path("x"));
  p.x = read_position(arrays, "x", std::nullopt);
  p.total = *total;
  p.y = read_position(arrays, "y", total);
  p.has_z = H5Lexists(arrays, "z", H5P_DEFAULT) > 0;
  if (options_.dim == 3 && !p.has_z)
    throw_input(path_, "{}: no such dataset, but 3-D particles were asked for", dataset_path("z"));
  if (p.has_z && options_.dim != 2) p.z = read_position(arrays, "z", total);
  if (p.x.empty()) throw_input(path_, "{}: no particles (0 values)", dataset_path("x"));
  return p;
}

std::shared_ptr<AttributeStore> PysphFile::read_attributes(hid_t arrays, std::size_t total, std::size_t n) {
  auto store = std::make_shared<AttributeStore>();
  for (const std::string& name : link_names(arrays)) {
    if (name == "x" || name == "y" || name == "z") continue;
    const Handle dataset = open_dataset(arrays, name.c_str(), dataset_path(name));
    if (!dataset.valid()) continue;  // a group or a dangling link
    const auto native = native_type(dataset.get());
    const auto length = length_1d(dataset.get());
    if (!native || !length || *length != total)
      continue;  // strided or per-array data, not one value per particle
    check_declared(path_, dataset.get(), total, scalar_size(native->type), dataset_path(name));
    Attribute& attribute = store->items.emplace_back();
    attribute.name = name;
    attribute.type = native->type;
    resize_huge(attribute.bytes, n * scalar_size(native->type));
    if (!read_values(dataset.get(), native->memory, attribute.bytes.data()))
      throw_input(path_, "{}: cannot read the data (damaged or truncated file)", dataset_path(name));
  }
  return store->items.empty() ? nullptr : store;
}

Hdf5Shape PysphFile::shape() {
  const QuietErrors quiet;
  const Handle file = open_file();
  const Handle arrays = open_arrays(file.get());
  const Positions p = read_positions(arrays.get(), true);
  return {p.total, p.has_z};
}

ParticleData PysphFile::read() {
  const QuietErrors quiet;
  const Handle file = open_file();
  const Handle arrays = open_arrays(file.get());
  const Positions p = read_positions(arrays.get(), false);
  const bool flat = std::all_of(p.z.begin(), p.z.end(), [](double v) { return v == 0.0; });
  const int dim = options_.dim != 0 ? options_.dim : (flat ? 2 : 3);
  const std::size_t n = p.x.size(), first = range_ ? range_->begin : 0;
  const std::vector<double>* axes[3] = {&p.x, &p.y, &p.z};
  ParticleData data;
  data.dim = dim;
  data.source = path_;
  resize_huge(data.coordinates, n * static_cast<std::size_t>(dim));
  for (int a = 0; a < dim; ++a) {
    for (std::size_t i = 0; i < n; ++i) {
      const double value = (*axes[a])[i];
      if (!std::isfinite(value))
        throw_input(path_, "{}: particle {} is {}", dataset_path(std::string(1, "xyz"[a])), first + i, value);
      data.coordinates[i * static_cast<std::size_t>(dim) + static_cast<std::size_t>(a)] = value;
    }
  }
  data.attributes = read_attributes(arrays.get(), p.total, n);
  data.time = solver_time(file.get());
  return data;
}

}  // namespace

namespace {

// libhdf5 runs in a child process (child_process.hpp says why) unless the options say otherwise:
// `compute` runs there, `send` writes its result to the pipe and `receive` reads it back; the child's
// errors come back as the parent's.
template <typename Result>
Result in_libhdf5_process(const std::filesystem::path& path, const ReadOptions& options,
                          const std::function<Result()>& compute, void (*send)(ChildOutput&, const Result&),
                          Result (*receive)(ChildInput&)) {
  if (options.hdf5_isolation == ReadOptions::Isolation::in_process || !child_processes_enabled())
    return compute();
  Result result;
  run_in_child(
      path, "libhdf5", [&](ChildOutput& out) { send(out, compute()); },
      [&](ChildInput& in) { result = receive(in); });
  return result;
}

ParticleData read_in_child(const std::filesystem::path& path, const ReadOptions& options,
                           const std::function<ParticleData()>& read) {
  ParticleData data =
      in_libhdf5_process<ParticleData>(path, options, read, send_particles, receive_particles);
  data.source = path;
  return data;
}

ParticleData read_pysph(const std::filesystem::path& path, const ReadOptions& options,
                        std::optional<Range> range) {
  try {
    return PysphFile(path, options, range).read();
  } catch (const std::bad_alloc&) {
    throw_input(path, "not enough memory for the datasets it declares");
  }
}

}  // namespace

ParticleData read_hdf5(const std::filesystem::path& path, const ReadOptions& options) {
  return read_in_child(path, options, [&] { return read_pysph(path, options, std::nullopt); });
}

Hdf5Shape hdf5_shape(const std::filesystem::path& path, const ReadOptions& options) {
  require_regular_file(path);
  const auto compute = [&] { return PysphFile(path, options, Range{0, 1}).shape(); };
  const auto send = [](ChildOutput& out, const Hdf5Shape& shape) { out.write(&shape, sizeof shape); };
  const auto receive = [](ChildInput& in) {
    Hdf5Shape shape;
    in.read(&shape, sizeof shape);
    return shape;
  };
  return in_libhdf5_process<Hdf5Shape>(path, options, compute, send, receive);
}

ParticleData read_hdf5_range(const std::filesystem::path& path, std::size_t begin, std::size_t end,
                             const ReadOptions& options) {
  if (begin >= end) throw_internal(path, "an empty range of particles {}..{}", begin, end);
  return read_in_child(path, options, [&] { return read_pysph(path, options, Range{begin, end}); });
}

}  // namespace brink::io
