// Messages that named the wrong cause (issue 27): out of file descriptors read as a damaged HDF5 file,
// and a missing --times file as a time that is "not a finite number".
#include <gtest/gtest.h>

#include "brink/features.hpp"
#include "cli/cli_support.hpp"

namespace brink {
namespace {

TEST(MessagesCli, TooFewFileDescriptorsIsNamedNotADamagedFile) {
  if (!has_feature("hdf5")) GTEST_SKIP() << "built without HDF5";
  test::Scratch dir;
  std::filesystem::copy_file(std::filesystem::path(BRINK_SOURCE_DIR) / "fuzz/corpus/hdf5/fluid3d.h5",
                             dir / "fluid.h5");
  // Descriptors 3 to 9 that the test runner left open are closed first, so that 0, 1 and 2 alone are
  // open: the loader opens one library at a time, libhdf5 then gets one or two, fewer than it needs.
  for (const char* limit : {"4", "5"}) {
    SCOPED_TRACE(limit);
    const std::string line = std::string("exec 3>&- 4>&- 5>&- 6>&- 7>&- 8>&- 9>&-; ulimit -n ") + limit +
                             "; " + test::brink_line("detect fluid.h5 -o o.txt --rho 1 -q");
    const auto r = test::run_in(dir.path(), line);
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("fluid.h5: cannot open: Too many open files (ulimit -n)"), std::string::npos)
        << r.err;
  }
}

TEST(MessagesCli, MissingTimesFileSaysItDoesNotExist) {
  test::Scratch dir;
  dir.write("f_1.xyz", "0 0 0\n1 0 0\n0 1 0\n0 0 1\n");
  dir.write("f_2.xyz", "0 0 0\n1 0 0\n0 1 0\n0 0 1\n");
  const auto r = dir.brink("detect f_{}.xyz -o o_{}.txt --times gone.txt --rho 1 -q");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("--times gone.txt: no such file"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace brink
