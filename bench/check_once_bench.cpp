// What checking a frame's positions once saves: the seconds of one check_points() pass (which also
// finds the lower corner) and of one lower_corner() pass, each the median of 21, on one thread. A 3D
// reconstruct frame made three checks and three lower-corner passes before (hpr, normals, surface) and
// makes one check now. Usage: check_once_bench [FRAME] (default: the bundled bunny).
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

#include "brink/io.hpp"
#include "brink/points.hpp"
#include "spatial/point_copy.hpp"

namespace {

template <class Call>
double median_seconds(Call&& call) {
  std::vector<double> seconds;
  for (int r = 0; r < 21; ++r) {
    const auto start = std::chrono::steady_clock::now();
    call();
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::nth_element(seconds.begin(), seconds.begin() + 10, seconds.end());
  return seconds[10];
}

}  // namespace

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : std::string(BRINK_SOURCE_DIR) + "/data/bunny_volume_14k.ply";
  const brink::io::ParticleData data = brink::io::read_particles(path);
  double sink = 0.0;  // keeps the passes from being optimised away
  const double check =
      median_seconds([&] { sink += brink::check_points(data.coordinates, data.dim).lower()[0]; });
  const double lower = median_seconds([&] {
    sink += data.dim == 3 ? brink::lower_corner<3>(data.coordinates, 1)[0]
                          : brink::lower_corner<2>(data.coordinates, 1)[0];
  });
  fmt::print("{}: {} particles, {}D\n", path, data.size(), data.dim);
  fmt::print("check_points (one pass, lower corner included): {:.3f} ms\n", 1e3 * check);
  fmt::print("lower_corner, one thread:                       {:.3f} ms\n", 1e3 * lower);
  // The checks before had no lower corner in them: timed as this one, the saving is an upper bound.
  fmt::print(
      "a 3D reconstruct frame: 3 checks + 3 lower corners before, 1 check now: at most {:.3f} ms saved\n",
      1e3 * (2 * check + 3 * lower));
  return sink == 12345.678 ? 1 : 0;
}
