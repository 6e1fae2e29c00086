// A file's particle attributes, by name, as brink::interpolate_attributes() takes them.
#include <fmt/format.h>

#include "brink/error.hpp"
#include "brink/mesh_io.hpp"
#include "io/core/attribute_store.hpp"

namespace brink::io {

NamedAttributes particle_attributes(const ParticleData& data, std::span<const std::string> names) {
  NamedAttributes out;
  out.values.reserve(names.size());
  const std::size_t n = data.size();
  for (const std::string& name : names) {
    const Attribute* found = nullptr;
    if (data.attributes)
      for (const Attribute& a : data.attributes->items)
        if (a.name == name) found = &a;
    if (!found) {
      std::string have;
      if (data.attributes)
        for (const Attribute& a : data.attributes->items) have += (have.empty() ? "" : ", ") + a.name;
      throw InputError(fmt::format("attributes: no particle attribute '{}' to interpolate ({})", name,
                                   have.empty() ? "the particles have none" : "they have " + have));
    }
    std::vector<double>& v = out.values.emplace_back(n * static_cast<std::size_t>(found->components));
    for (std::size_t i = 0; i < n; ++i)
      for (int k = 0; k < found->components; ++k)
        v[i * static_cast<std::size_t>(found->components) + static_cast<std::size_t>(k)] =
            found->as_double(i, k);
    out.attributes.push_back({name, found->components, found->type == AttributeType::float32, v});
  }
  return out;
}

InterpolationStats interpolate_attributes(SurfaceMesh& mesh, const ParticleData& data,
                                          std::span<const std::string> names,
                                          const AttributeInterpolation& options) {
  const NamedAttributes named = particle_attributes(data, names);
  return brink::interpolate_attributes(mesh, data.coordinates, data.dim, named.attributes, options);
}

}  // namespace brink::io
