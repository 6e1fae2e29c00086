#include "cli/viewpoint_output.hpp"

#include <fmt/format.h>

#include "brink/io.hpp"

namespace brink::cli {

void write_viewpoints(io::OutputSet& outputs, const std::filesystem::path& path,
                      const std::vector<Viewpoint>& viewpoints, int dim) {
  io::ParticleData points;
  points.dim = dim;
  std::vector<std::uint8_t> kind;
  for (const auto& v : viewpoints) {
    for (int k = 0; k < dim; ++k) points.coordinates.push_back(v.position[k]);
    kind.push_back(static_cast<std::uint8_t>(v.kind));
  }
  const io::LabelColumn column{"kind", kind};
  io::WriteOptions options;
  // Text viewpoints carry their positions: "x y [z] kind", unlike the label-only .txt of particles.
  const std::string format = io::output_format(path);
  if (format == "text" || format == "xyz") options.format = "xyz";
  outputs.write(path, points, std::span<const io::LabelColumn>(&column, 1), options);
}

}  // namespace brink::cli
