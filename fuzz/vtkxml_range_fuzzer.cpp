// The point ranges an MPI rank reads of a .vtu against the whole-file reader (issue 14): the probe
// never throws, and for any input it takes, every split into one to three ranges gives what the
// ranks give together. Joined in order they are the whole reader's particles, attributes and time;
// when the whole reader fails, the first range that fails fails with its message (the ranks agree on
// the lowest failing rank's), and any other failure aborts. (Points of a VTK file are 3-D whatever
// the dimension asked for; --dim 2 under MPI is the MPI tests' business.)
#include <cstdlib>
#include <cstring>
#include <string>

#include "brink/error.hpp"
#include "brink/io.hpp"
#include "fuzz_support.hpp"
#include "io/partial_read.hpp"

namespace {

// `share` is particles [begin, begin + share.size()) of `whole`.
bool is_slice(const brink::io::ParticleData& share, const brink::io::ParticleData& whole, std::size_t begin) {
  if (share.dim != whole.dim || share.time != whole.time) return false;
  const std::size_t d = static_cast<std::size_t>(whole.dim);
  if (share.coordinates.size() > whole.coordinates.size() - begin * d) return false;
  if (std::memcmp(share.coordinates.data(), whole.coordinates.data() + begin * d,
                  share.coordinates.size() * sizeof(double)) != 0)
    return false;
  const auto mine = brink::io::attribute_values(share), all = brink::io::attribute_values(whole);
  if (mine.size() != all.size()) return false;
  for (std::size_t a = 0; a < all.size(); ++a) {
    if (mine[a].info.name != all[a].info.name || mine[a].info.type != all[a].info.type ||
        mine[a].info.components != all[a].info.components)
      return false;
    const std::size_t width = all[a].bytes.size() / whole.size();
    if (mine[a].bytes.size() != share.size() * width ||
        (!mine[a].bytes.empty() &&
         std::memcmp(mine[a].bytes.data(), all[a].bytes.data() + begin * width, mine[a].bytes.size()) != 0))
      return false;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = brink_fuzz::write_input(data, size, "input.vtu");
  brink::io::ReadOptions options;
  options.format = "vtkxml";
  const auto count = brink::io::vtk_xml_point_range_count(path, options);  // throws nothing
  if (!count) return 0;
  brink::io::ParticleData whole;
  std::string whole_error;
  try {
    whole = brink::io::read_particles(path, options);
  } catch (const brink::InputError& e) {
    whole_error = e.what();
  }
  if (whole_error.empty() && whole.size() != *count) std::abort();
  for (std::size_t parts = 1; parts <= 3; ++parts) {
    std::string first_error;
    for (std::size_t r = 0; r < parts; ++r) {
      const std::size_t begin = *count * r / parts, end = *count * (r + 1) / parts;
      if (begin == end) continue;
      try {
        const brink::io::ParticleData share = brink::io::read_vtk_xml_point_range(path, begin, end, options);
        if (share.size() != end - begin) std::abort();
        if (whole_error.empty() && !is_slice(share, whole, begin)) std::abort();
      } catch (const brink::InputError& e) {
        if (first_error.empty()) first_error = e.what();
      }
    }
    if (first_error != whole_error) std::abort();
  }
  return 0;
}
