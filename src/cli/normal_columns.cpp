#include "cli/normal_columns.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstring>
#include <memory>

#include "brink/error.hpp"
#include "brink/formats.hpp"
#include "io/attribute_store.hpp"

namespace brink::cli {

io::ParticleData with_normals(const io::ParticleData& data, const std::vector<double>& normals) {
  auto store = std::make_shared<io::AttributeStore>();
  const char* names[3] = {"nx", "ny", "nz"};
  if (data.attributes)
    for (const io::Attribute& a : data.attributes->items)
      if (std::none_of(names, names + data.dim, [&](const char* n) { return a.name == n; }))
        store->items.push_back(a);
  const std::size_t n = data.size();
  for (int k = 0; k < data.dim; ++k) {
    io::Attribute a;
    a.name = names[k];
    a.bytes.resize(n * sizeof(double));
    for (std::size_t i = 0; i < n; ++i)
      std::memcpy(a.bytes.data() + i * sizeof(double), &normals[i * data.dim + k], sizeof(double));
    store->items.push_back(std::move(a));
  }
  io::ParticleData out = data;
  out.attributes = std::move(store);
  return out;
}

namespace {

// ".ply or .vtk": the particle formats whose rows hold normals.
std::string normal_extensions() {
  std::vector<std::string> ext;
  for (const io::FileFormat& f : io::file_formats())
    if (f.normals) ext.emplace_back(f.extension);
  std::string out;
  for (std::size_t i = 0; i < ext.size(); ++i) out += (i == 0 ? "" : i + 1 == ext.size() ? " or " : ", ") + ext[i];
  return out;
}

}  // namespace

void check_normals_output(const std::filesystem::path& output) {
  const io::FileFormat* f = io::format_of(output);
  if (!f || !f->normals)
    throw InputError(fmt::format("{}: --normals needs a {} output (attributes nx ny nz)", output.string(),
                                 normal_extensions()));
}

}  // namespace brink::cli
