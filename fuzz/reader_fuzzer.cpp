// One reader through the public API, the format forced (BRINK_FUZZ_FORMAT names it at compile time):
// any input must end in particles or a brink::InputError, never a signal, a hang or a sanitizer report.
#include <cmath>
#include <cstdlib>
#include <string_view>

#include "brink/error.hpp"
#include "brink/io.hpp"
#include "fuzz_support.hpp"

#ifdef BRINK_FUZZ_HDF5
// libhdf5's metadata cache mallocs sizes read from a damaged file; a normal malloc returns null there
// and libhdf5 reports an error, so let ASan's malloc do the same (operator new, which brink allocates
// with, still aborts on a huge size). Leaks are suppressed only where libhdf5 allocated them: after
// some damaged files it keeps memory in its global state (848 bytes here, 2026-12-18), which brink's
// own reads never see, since they run in a child process that ends after each file.
extern "C" const char* __asan_default_options() {
  return "allocator_may_return_null=1";
}
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libhdf5_serial.so\n";
}
// brink reads HDF5 in a child process (src/io/core/child_process.hpp), whose coverage libFuzzer would not
// see: read it here. libhdf5's own crashes then end the harness; `make fuzz` runs this one in libFuzzer's
// fork mode, which records them and goes on (they are the child process's to contain: io_tests).
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  setenv("BRINK_IN_PROCESS", "1", 1);
  return 0;
}
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // The extension is neutral, so only the forced format decides.
  const auto path = brink_fuzz::write_input(data, size, "input.bin");
  brink::io::ReadOptions options;
  options.format = BRINK_FUZZ_FORMAT;
  // The first byte also picks a forced dimension now and then (0 = from the file).
  if (size > 0 && (data[0] & 0xF0) == 0xA0) options.dim = 2 + (data[0] & 1);
  // ... or, for text, coordinate columns by number or by name, and dropping a varying z.
  if (size > 0 && (data[0] & 0xF0) == 0xB0 && std::string_view(BRINK_FUZZ_FORMAT) == "text") {
    if (data[0] & 1)
      options.columns = {"2", "1"};
    else
      options.columns = {"Pos.x", "Pos.y", "Pos.z [m]"};
    options.dim = (data[0] & 2) ? 2 : 0;
    options.drop_z = (data[0] & 4) != 0;
  }
  try {
    const brink::io::ParticleData particles = brink::io::read_particles(path, options);
    brink_fuzz::check_read(particles);
    (void)brink::io::describe_attributes(particles);
  } catch (const brink::InputError&) {
  }
  return 0;
}
