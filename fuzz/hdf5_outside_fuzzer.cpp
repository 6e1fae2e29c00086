// The HDF5 reader's refusal of data outside its file (issue 27 #2): external links, HDF5 external
// storage and virtual datasets. Beside every input lie the files such a damaged or crafted input may
// name (target.h5, a valid PySPH file, and raw.bin, raw doubles; fuzz/make_hdf5_seeds.c writes seeds
// naming them), and libhdf5's prefixes for relative names point there, so following one would succeed.
// An inotify watch on that folder sees every open: a read that opens any file but its input aborts,
// whether it then succeeds or fails. Otherwise as reader_fuzzer: particles or an InputError.
#include <hdf5.h>
#include <sys/inotify.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>

#include "brink/error.hpp"
#include "brink/io.hpp"
#include "fuzz_support.hpp"

// As in reader_fuzzer's HDF5 build: libhdf5 mallocs sizes read from damaged files, and keeps some
// memory in its global state after them.
extern "C" const char* __asan_default_options() {
  return "allocator_may_return_null=1";
}
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libhdf5_serial.so\n";
}

namespace {

const char* const kInput = "input.h5";
int watch_fd = -1;

void write_target(const std::filesystem::path& path) {
  const double x[4] = {7, 8, 9, 10}, y[4] = {0, 0, 1, 1}, z[4] = {0, 0.5, 0.25, 1};
  const hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  const hid_t p = H5Gcreate2(f, "particles", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const hid_t fl = H5Gcreate2(p, "fluid", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const hid_t a = H5Gcreate2(fl, "arrays", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const hsize_t n = 4;
  const hid_t space = H5Screate_simple(1, &n, nullptr);
  for (const auto& [name, values] : {std::pair{"x", x}, std::pair{"y", y}, std::pair{"z", z}}) {
    const hid_t d = H5Dcreate2(a, name, H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values);
    H5Dclose(d);
  }
  H5Sclose(space);
  H5Gclose(a);
  H5Gclose(fl);
  H5Gclose(p);
  if (H5Fclose(f) < 0) std::abort();
}

// The names of the files opened in the watched folder since the last call, but the input.
std::string other_opens() {
  std::string others;
  alignas(inotify_event) char buffer[4096];
  for (;;) {
    const ssize_t got = ::read(watch_fd, buffer, sizeof buffer);
    if (got <= 0) return others;
    for (ssize_t at = 0; at < got;) {
      const auto* event = reinterpret_cast<const inotify_event*>(buffer + at);
      if (event->len > 0 && std::strcmp(event->name, kInput) != 0) others += std::string(" ") + event->name;
      at += static_cast<ssize_t>(sizeof(inotify_event) + event->len);
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  setenv("BRINK_IN_PROCESS", "1", 1);  // read here, not in a child whose coverage libFuzzer misses
  const std::filesystem::path dir = brink_fuzz::scratch_dir();
  // Where libhdf5 looks for the relative names of external links, external storage and VDS sources
  // (besides the input's own folder, which is this one too).
  for (const char* prefix : {"HDF5_EXT_PREFIX", "HDF5_EXTFILE_PREFIX", "HDF5_VDS_PREFIX"})
    setenv(prefix, dir.c_str(), 1);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  write_target(dir / "target.h5");
  const double raw[4] = {7, 8, 9, 10};
  brink_fuzz::write_input(reinterpret_cast<const std::uint8_t*>(raw), sizeof raw, "raw.bin");
  watch_fd = inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
  if (watch_fd < 0 || inotify_add_watch(watch_fd, dir.c_str(), IN_OPEN) < 0) std::abort();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = brink_fuzz::write_input(data, size, kInput);
  (void)other_opens();  // the writes above and anything before
  brink::io::ReadOptions options;
  options.format = "hdf5";
  try {
    const brink::io::ParticleData particles = brink::io::read_particles(path, options);
    brink_fuzz::check_read(particles);
  } catch (const brink::InputError&) {
  }
  // The watch's own check: BRINK_FUZZ_WATCH_TEST=1 opens target.h5 here, as a read following an
  // external link would, and every input must then abort.
  if (std::getenv("BRINK_FUZZ_WATCH_TEST"))
    std::fclose(std::fopen((brink_fuzz::scratch_dir() / "target.h5").c_str(), "rb"));
  const std::string others = other_opens();
  if (!others.empty()) {
    std::fprintf(stderr, "hdf5_outside: reading the input opened%s\n", others.c_str());
    std::abort();
  }
  return 0;
}
