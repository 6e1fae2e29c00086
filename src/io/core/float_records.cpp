#include "io/core/float_records.hpp"

#include <cmath>
#include <cstring>

#include "io/core/huge_pages.hpp"
#include "io/core/io_error.hpp"

namespace brink::io {

ParticleData positions_from_float_records(const std::filesystem::path& path, const FloatRecords& records,
                                          int dim, const RecordNaming& naming) {
  bool has_z = dim == 3;
  for (std::size_t i = 0; dim == 0 && i < records.count && !has_z; ++i) {
    float z;
    std::memcpy(&z, records.first + i * records.stride + 8, 4);
    to_from_host(reinterpret_cast<std::byte*>(&z), 1, 4, records.order);
    has_z = z != 0.0f;  // -0 too
  }
  const std::size_t kept = has_z ? 3 : 2;
  ParticleData data;
  data.dim = static_cast<int>(kept);
  data.source = path;
  resize_huge(data.coordinates, records.count * kept);
  for (std::size_t i = 0; i < records.count; ++i) {
    float xyz[3];
    std::memcpy(xyz, records.first + i * records.stride, sizeof xyz);
    to_from_host(reinterpret_cast<std::byte*>(xyz), 3, 4, records.order);
    for (std::size_t k = 0; k < kept; ++k) {
      if (!std::isfinite(xyz[k]))
        throw_input(path, "{}byte {}: {} {}: {} is {}", naming.prefix,
                    naming.first_byte + i * records.stride + 4 * k, naming.noun, i, "xyz"[k], xyz[k]);
      data.coordinates[i * kept + k] = xyz[k];
    }
  }
  return data;
}

}  // namespace brink::io
