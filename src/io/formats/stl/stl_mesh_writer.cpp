// Surface meshes as binary STL: one record per triangle with its unit normal.
#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <vector>

#include "brink/surface.hpp"
#include "io/core/atomic_file.hpp"
#include "io/core/byte_order.hpp"
#include "io/formats.hpp"

namespace brink::io {

void write_mesh_stl(AtomicFile& out, const SurfaceMesh& mesh) {
  char header[80] = {};
  std::snprintf(header, sizeof header, "binary STL written by brink");
  out.append(header, sizeof header);
  std::uint32_t count = static_cast<std::uint32_t>(mesh.triangle_count());
  to_from_host(reinterpret_cast<std::byte*>(&count), 1, 4, ByteOrder::little);
  out.append(&count, sizeof count);
  std::vector<std::byte> record(50);
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const double* p[3];
    for (int k = 0; k < 3; ++k) p[k] = &mesh.vertices[3 * std::size_t(mesh.triangles[3 * t + k])];
    double u[3], w[3];
    for (int k = 0; k < 3; ++k) u[k] = p[1][k] - p[0][k], w[k] = p[2][k] - p[0][k];
    double n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    float f[12];
    for (int k = 0; k < 3; ++k) f[k] = len > 0 ? static_cast<float>(n[k] / len) : 0.0f;
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) f[3 + 3 * c + k] = static_cast<float>(p[c][k]);
    std::memcpy(record.data(), f, 48);
    to_from_host(record.data(), 12, 4, ByteOrder::little);
    out.append(record.data(), record.size());  // the last two bytes: attribute count 0
  }
}

}  // namespace brink::io
