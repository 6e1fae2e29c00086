// Raw positions as splashsurf reads a binary .xyz: little-endian float32 x y z triples, no header, no
// attributes. Named "raw3f" (extension .raw3f) so that it never clashes with text .xyz files.
#include "io/core/float_records.hpp"
#include "io/core/io_error.hpp"
#include "io/formats.hpp"

namespace brink::io {

ParticleData read_raw3f(const std::filesystem::path& path, std::string_view bytes,
                        const ReadOptions& options) {
  constexpr std::size_t kRecord = 12;
  if (bytes.size() % kRecord != 0)
    throw_input(
        path,
        "byte {}: {} bytes are not a whole number of 12-byte float32 x y z triples ({} bytes left over)",
        bytes.size() - bytes.size() % kRecord, bytes.size(), bytes.size() % kRecord);
  return positions_from_float_records(path,
                                      {bytes.data(), bytes.size() / kRecord, kRecord, ByteOrder::little},
                                      options.dim, {"", 0, "particle"});
}

}  // namespace brink::io
