// The hyperslabs an MPI rank reads of a PySPH HDF5 file (built with BRINK_WITH_HDF5): every split
// gives back exactly the whole-file reader's particles, and a bad value's message is the whole file's.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "brink/error.hpp"
#include "io/partial_read.hpp"
#include "share/share_slices.hpp"
#include "support/pysph_file.hpp"

namespace brink {
namespace {

using test::expect_slice;
using test::TempDir;
namespace fs = std::filesystem;

// A PySPH file of n particles: x = i / 2, y = -i / 4 (NaN at nan_at), z = sin(i / 10) or 0.
void write_pysph(const fs::path& path, std::size_t n, bool flat_z, std::size_t nan_at) {
  std::vector<double> c(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    c[3 * i] = 0.5 * static_cast<double>(i);
    c[3 * i + 1] = i == nan_at ? NAN : -0.25 * static_cast<double>(i);
    c[3 * i + 2] = flat_z ? 0.0 : std::sin(0.1 * static_cast<double>(i));
  }
  test::write_pysph(path, c, 3);
}

TEST(PartialRead, EveryRangeOfAPysphHdf5FileIsTheWholeReadersSlice) {
  const TempDir dir;
  write_pysph(dir / "run.h5", 500, false, 1000);
  write_pysph(dir / "flat.h5", 300, true, 1000);
  // --dim 2 and a file's own dimension with z all 0 are the whole frame's decisions (the MPI reader
  // reads z, then drops it over all ranks); every range of a given dimension is the whole's slice.
  for (const auto& [name, dim] : {std::pair{"run.h5", 0}, std::pair{"run.h5", 3}, std::pair{"flat.h5", 3}}) {
    {
      io::ReadOptions options;
      options.dim = dim;
      const io::ParticleData whole = io::read_particles(dir / name, options);
      const io::Hdf5Shape shape = io::hdf5_shape(dir / name, options);
      ASSERT_EQ(shape.count, whole.size());
      EXPECT_TRUE(shape.has_z);
      for (std::size_t parts = 1; parts <= 4; ++parts)
        for (std::size_t r = 0; r < parts; ++r) {
          const std::size_t begin = shape.count * r / parts, end = shape.count * (r + 1) / parts;
          expect_slice(io::read_hdf5_range(dir / name, begin, end, options), whole, begin, end);
        }
    }
  }
  write_pysph(dir / "nan.h5", 300, false, 211);
  std::string whole_error, share_error;
  try {
    io::read_particles(dir / "nan.h5");
  } catch (const InputError& e) {
    whole_error = e.what();
  }
  try {
    io::read_hdf5_range(dir / "nan.h5", 200, 250, {});
  } catch (const InputError& e) {
    share_error = e.what();
  }
  EXPECT_NE(whole_error.find("/particles/fluid/arrays/y: particle 211 is nan"), std::string::npos)
      << whole_error;
  EXPECT_EQ(share_error, whole_error);
  io::ReadOptions other;
  other.array = "solid";
  EXPECT_THROW(io::hdf5_shape(dir / "run.h5", other), InputError);
}

}  // namespace
}  // namespace brink
