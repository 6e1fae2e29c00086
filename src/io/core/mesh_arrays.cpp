#include "io/core/mesh_arrays.hpp"

#include <fmt/format.h>

#include <cstring>
#include <set>

#include "brink/error.hpp"
#include "io/core/atomic_file.hpp"

namespace brink::io {
namespace {

template <class T, class From>
void append_as(AtomicFile& out, const From* values, std::size_t count, ByteOrder order) {
  constexpr std::size_t chunk = 1 << 14;
  std::vector<T> converted;
  for (std::size_t i = 0; i < count; i += chunk) {
    const std::size_t n = std::min(chunk, count - i);
    converted.assign(values + i, values + i + n);
    auto* bytes = reinterpret_cast<std::byte*>(converted.data());
    to_from_host(bytes, n, sizeof(T), order);
    out.append(bytes, n * sizeof(T));
  }
}

}  // namespace

void check_mesh_arrays(const std::filesystem::path& path, const SurfaceMesh& mesh) {
  const std::size_t n = mesh.vertex_count();
  if (!mesh.normals.empty() && mesh.normals.size() != 3 * n)
    throw InputError(fmt::format("{}: {} normal components for {} vertices (3 each)", path.string(),
                                 mesh.normals.size(), n));
  std::set<std::string> names = {"Normals"};
  for (const MeshAttribute& a : mesh.attributes) {
    if (a.name.empty()) throw InputError(fmt::format("{}: a vertex attribute without a name", path.string()));
    if (!names.insert(a.name).second)
      throw InputError(fmt::format("{}: two vertex arrays are named '{}'", path.string(), a.name));
    if (a.components < 1 || a.values.size() != n * static_cast<std::size_t>(a.components))
      throw InputError(fmt::format("{}: vertex attribute '{}' has {} values for {} vertices x {} components",
                                   path.string(), a.name, a.values.size(), n, a.components));
  }
}

void append_doubles(AtomicFile& out, const double* values, std::size_t count, ByteOrder order) {
  append_as<double>(out, values, count, order);
}
void append_int32(AtomicFile& out, const std::int32_t* values, std::size_t count, ByteOrder order) {
  append_as<std::int32_t>(out, values, count, order);
}
void append_int64(AtomicFile& out, const std::int64_t* values, std::size_t count, ByteOrder order) {
  append_as<std::int64_t>(out, values, count, order);
}

void append_attribute(AtomicFile& out, const MeshAttribute& attribute, ByteOrder order) {
  if (attribute.float32)
    append_as<float>(out, attribute.values.data(), attribute.values.size(), order);
  else
    append_as<double>(out, attribute.values.data(), attribute.values.size(), order);
}

std::string single_word(std::string_view name) {
  std::string out(name);
  for (char& c : out)
    if (static_cast<unsigned char>(c) <= ' ' || c == 127) c = '_';
  return out;
}

}  // namespace brink::io
