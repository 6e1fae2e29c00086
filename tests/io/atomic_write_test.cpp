// Output is all or nothing: failed writes leave neither a partial file nor a temporary behind, and a
// failed write (here a file size limit, as for a full disk) is the environment's InputError.
#include <signal.h>
#include <sys/resource.h>

#include <array>
#include <vector>

#include "io_test_support.hpp"

namespace brink::io::test {
namespace {

ParticleData many_points(std::size_t n) {
  ParticleData data;
  data.dim = 3;
  data.coordinates.resize(3 * n);
  for (std::size_t i = 0; i < data.coordinates.size(); ++i)
    data.coordinates[i] = 0.5 * static_cast<double>(i);
  return data;
}

// Caps the size of files this process may write, restoring the old limit when it goes.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    ::getrlimit(RLIMIT_FSIZE, &old_);
    old_handler_ = ::signal(SIGXFSZ, SIG_IGN);  // a write past the limit then fails with EFBIG instead
    rlimit capped = old_;
    capped.rlim_cur = bytes;
    ::setrlimit(RLIMIT_FSIZE, &capped);
  }
  ~FileSizeLimit() {
    ::setrlimit(RLIMIT_FSIZE, &old_);
    ::signal(SIGXFSZ, old_handler_);
  }

 private:
  rlimit old_{};
  void (*old_handler_)(int) = nullptr;
};

TEST(AtomicWrite, SuccessLeavesOnlyTheTarget) {
  ScratchDir dir;
  for (const char* name : {"a.ply", "b.vtk"}) write_particles(dir / name, many_points(10), {});
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"a.ply", "b.vtk"}));
}

TEST(AtomicWrite, MissingDirectoryIsAnInputErrorNamingThePath) {
  ScratchDir dir;
  const auto target = dir / "no/such/dir/out.ply";
  expect_input_error([&] { write_particles(target, many_points(3), {}); },
                     {target.string(), "does not exist"});
  EXPECT_TRUE(dir.entries().empty());
}

TEST(AtomicWrite, TargetThatIsADirectoryIsAnInputError) {
  ScratchDir dir;
  std::filesystem::create_directory(dir / "taken.vtk");
  expect_input_error([&] { write_particles(dir / "taken.vtk", many_points(3), {}); },
                     {"taken.vtk", "directory"});
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"taken.vtk"}));
}

TEST(AtomicWrite, FailureMidWriteLeavesNoFileAndKeepsTheOldOne) {
  ScratchDir dir;
  write_file(dir / "old.ply", "previous content");
  for (const char* name : {"old.ply", "new.vtk"}) {
    bool threw = false;
    {
      const FileSizeLimit limit(4096);  // far below the 2.4 MB the write needs
      try {
        write_particles(dir / name, many_points(100000), {});
      } catch (const InputError& error) {
        threw = true;
        EXPECT_NE(std::string(error.what()).find(name), std::string::npos) << error.what();
        // EFBIG named as the limit it is (strerror's "File too large" does not say which limit).
        EXPECT_NE(std::string(error.what()).find("file size limit exceeded (ulimit -f)"), std::string::npos)
            << error.what();
      }
    }
    EXPECT_TRUE(threw) << name;
  }
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"old.ply"}));
  EXPECT_EQ(read_file(dir / "old.ply"), "previous content");
}

TEST(AtomicWrite, BadLabelOrMaskSizesAreRejectedBeforeWriting) {
  ScratchDir dir;
  const std::array<std::uint8_t, 2> two = {1, 0};
  const LabelColumn labels[] = {{"boundary", two}};
  expect_input_error([&] { write_particles(dir / "l.ply", many_points(3), labels); },
                     {"l.ply", "'boundary' has 2 values for 3 particles"});
  expect_input_error([&] { write_particles(dir / "k.ply", many_points(3), {}, keep_option(two)); },
                     {"k.ply", "keep mask has 2 entries for 3 particles"});
  EXPECT_TRUE(dir.entries().empty());
}

}  // namespace
}  // namespace brink::io::test
