#include "cli/normal_columns.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstring>
#include <memory>

#include "brink/error.hpp"
#include "brink/formats.hpp"
#include "io/core/attribute_store.hpp"

namespace brink::cli {

namespace {

// PLY's own names (Open3D and VTK's PLY reader take them as normals).
io::ParticleData with_normal_columns(const io::ParticleData& data, const std::vector<double>& normals) {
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

// VTK's: one 3-component array "Normals" with the normals role (2D normals get z = 0, as the points do).
io::ParticleData with_normals_array(const io::ParticleData& data, const std::vector<double>& normals) {
  auto store = std::make_shared<io::AttributeStore>();
  if (data.attributes)
    for (const io::Attribute& a : data.attributes->items)
      if (a.name != "Normals") store->items.push_back(a);
  const std::size_t n = data.size();
  const std::size_t dim = static_cast<std::size_t>(data.dim);
  io::Attribute a;
  a.name = "Normals";
  a.components = 3;
  a.role = io::AttributeRole::normals;
  std::vector<double> xyz(3 * n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < dim; ++k) xyz[3 * i + k] = normals[i * dim + k];
  a.bytes.resize(xyz.size() * sizeof(double));
  std::memcpy(a.bytes.data(), xyz.data(), a.bytes.size());
  store->items.push_back(std::move(a));
  io::ParticleData out = data;
  out.attributes = std::move(store);
  return out;
}

}  // namespace

io::ParticleData with_normals(const io::ParticleData& data, const std::vector<double>& normals,
                              const std::filesystem::path& output) {
  const io::FileFormat* f = io::format_of(output);
  return f && f->particles_as == "ply" ? with_normal_columns(data, normals)
                                       : with_normals_array(data, normals);
}

void check_normals_output(const std::filesystem::path& output) {
  const io::FileFormat* f = io::format_of(output);
  if (!f || !f->normals)
    throw InputError(fmt::format("{}: --normals needs a {} output", output.string(),
                                 io::alternatives(io::extensions_holding(&io::FileFormat::normals))));
}

}  // namespace brink::cli
