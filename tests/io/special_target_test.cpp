// An output path that names a FIFO, a device node or a socket (or a symlink to one) is refused: the
// atomic writer's rename would otherwise replace it by a regular file (issue 27). Every special file
// here is made in the test's own scratch folder; no real device is written to or replaced.
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstring>

#include "io_test_support.hpp"

namespace brink::io::test {
namespace {

ParticleData two_points() {
  ParticleData data;
  data.dim = 3;
  data.coordinates = {0, 0, 0, 1, 1, 1};
  return data;
}

mode_t kind_of(const std::filesystem::path& path) {
  struct stat info {};
  EXPECT_EQ(::lstat(path.c_str(), &info), 0) << path;
  return info.st_mode & S_IFMT;
}

// Writing to `target` fails naming it and its kind, and leaves the folder as it was: `target` still
// of kind `kind`, no temporary beside it.
void expect_refused(const ScratchDir& dir, const std::filesystem::path& target, std::string_view kind,
                    mode_t expected_type) {
  const std::vector<std::string> before = dir.entries();
  expect_input_error([&] { write_particles(target, two_points(), {}); },
                     {target.string(), "not a regular file", kind, "brink writes only regular files"});
  EXPECT_EQ(dir.entries(), before);
  EXPECT_EQ(kind_of(target), expected_type);
}

TEST(SpecialTarget, FifoIsRefusedAndStaysAFifo) {
  ScratchDir dir;
  ASSERT_EQ(::mkfifo((dir / "out.xyz").c_str(), 0600), 0);
  expect_refused(dir, dir / "out.xyz", "a FIFO", S_IFIFO);
}

TEST(SpecialTarget, CharacterDeviceIsRefusedAndStaysADevice) {
  ScratchDir dir;
  // /dev/full's numbers, but a node of our own in the scratch folder: nothing real is at stake.
  if (::mknod((dir / "out.ply").c_str(), S_IFCHR | 0600, ::makedev(1, 7)) != 0)
    GTEST_SKIP() << "mknod needs root: " << std::strerror(errno);
  expect_refused(dir, dir / "out.ply", "a character device", S_IFCHR);
}

TEST(SpecialTarget, SocketIsRefusedAndStaysASocket) {
  ScratchDir dir;
  const std::string path = (dir / "out.vtk").string();
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  ASSERT_LT(path.size(), sizeof address.sun_path);
  std::memcpy(address.sun_path, path.c_str(), path.size() + 1);
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address), 0);
  expect_refused(dir, dir / "out.vtk", "a socket", S_IFSOCK);
  ::close(fd);
}

TEST(SpecialTarget, SymlinkToAFifoIsRefused) {
  ScratchDir dir;
  ASSERT_EQ(::mkfifo((dir / "pipe").c_str(), 0600), 0);
  std::filesystem::create_symlink("pipe", dir / "out.ply");
  expect_refused(dir, dir / "out.ply", "a FIFO", S_IFLNK);
  EXPECT_EQ(kind_of(dir / "pipe"), S_IFIFO);
}

TEST(SpecialTarget, RegularFileAndDanglingSymlinkAreStillReplaced) {
  ScratchDir dir;
  write_file(dir / "old.ply", "previous content");
  std::filesystem::create_symlink("nowhere", dir / "link.ply");
  for (const char* name : {"old.ply", "link.ply"}) {
    write_particles(dir / name, two_points(), {});
    EXPECT_EQ(kind_of(dir / name), S_IFREG) << name;
  }
}

}  // namespace
}  // namespace brink::io::test
