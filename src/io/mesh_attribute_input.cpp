// io::interpolate_attributes(): a file's particle attributes, by name, onto a mesh.
#include <fmt/format.h>

#include "brink/error.hpp"
#include "brink/mesh_io.hpp"
#include "io/attribute_store.hpp"

namespace brink::io {

InterpolationStats interpolate_attributes(SurfaceMesh& mesh, const ParticleData& data,
                                          std::span<const std::string> names,
                                          const AttributeInterpolation& options) {
  std::vector<std::vector<double>> values;
  std::vector<ParticleAttribute> attributes;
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
    std::vector<double>& v = values.emplace_back(n * static_cast<std::size_t>(found->components));
    for (std::size_t i = 0; i < n; ++i)
      for (int k = 0; k < found->components; ++k)
        v[i * static_cast<std::size_t>(found->components) + static_cast<std::size_t>(k)] =
            found->as_double(i, k);
  }
  for (std::size_t a = 0; a < names.size(); ++a) {
    const Attribute* found = nullptr;
    for (const Attribute& item : data.attributes->items)
      if (item.name == names[a]) found = &item;
    attributes.push_back({names[a], found->components, found->type == ScalarType::float32, values[a]});
  }
  return brink::interpolate_attributes(mesh, data.coordinates, data.dim, attributes, options);
}

}  // namespace brink::io
