// One 2D frame through detect (HPR) -> normals -> curves, with the figures that docs/surfaces_2d.md
// tabulates, as one JSON object on stdout; optionally the curves and flags as files for the pictures.
//
//   curve_report INPUT --rho R [--field apss|imls|rbf] [--offset X] [--kernel-radius H] [--zalesak]
//                [--curves OUT.vtk|.vtp|.svg] [--flags OUT.txt] [--threads N]
//
// --zalesak compares the curves with Zalesak's analytic slotted disk (tests/support/slotted_disk.hpp):
// area change and symmetric difference in % of its area, distances of the curve's vertices to it in rho.
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>

#include "brink/curve.hpp"
#include "brink/detect.hpp"
#include "brink/error.hpp"
#include "brink/io.hpp"
#include "brink/normals.hpp"
#include "support/slotted_disk.hpp"

namespace {

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

int run(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: curve_report INPUT --rho R [options] (see the source)\n");
    return 1;
  }
  std::string input = argv[1], curves_out, flags_out;
  brink::CurveOptions co;
  bool zalesak = false;
  for (int a = 2; a < argc; ++a) {
    const std::string k = argv[a];
    auto value = [&]() -> std::string {
      if (a + 1 >= argc) throw brink::InputError(k + " needs a value");
      return argv[++a];
    };
    if (k == "--rho")
      co.rho = std::stod(value());
    else if (k == "--field") {
      const std::string f = value();
      co.field = f == "rbf"    ? brink::CurveField::rbf
                 : f == "imls" ? brink::CurveField::imls
                               : brink::CurveField::apss;
    } else if (k == "--offset")
      co.offset = std::stod(value());
    else if (k == "--kernel-radius")
      co.kernel_radius = std::stod(value());
    else if (k == "--cell-size")
      co.cell_size = std::stod(value());
    else if (k == "--band")
      co.band_radius = std::stod(value());
    else if (k == "--threads")
      co.threads = std::stoi(value());
    else if (k == "--zalesak")
      zalesak = true;
    else if (k == "--curves")
      curves_out = value();
    else if (k == "--flags")
      flags_out = value();
    else
      throw brink::InputError("unknown option " + k);
  }
  brink::io::ReadOptions ro;
  ro.dim = 2;
  const brink::io::ParticleData data = brink::io::read_particles(input, ro);

  brink::DetectOptions d;
  d.rho = co.rho;
  d.threads = co.threads;
  auto t = std::chrono::steady_clock::now();
  const brink::DetectResult detected = brink::detect_boundary(data.coordinates, 2, d);
  const double detect_s = seconds_since(t);

  brink::NormalOptions no;
  no.rho = co.rho;
  no.threads = co.threads;
  t = std::chrono::steady_clock::now();
  const std::vector<double> normals = brink::boundary_normals(data.coordinates, 2, detected.is_boundary, no);
  const double normals_s = seconds_since(t);

  t = std::chrono::steady_clock::now();
  const brink::CurveSet set = brink::reconstruct_curves(data.coordinates, detected.is_boundary, normals, co);
  const double curve_s = seconds_since(t);

  std::size_t holes = 0;
  for (const auto& c : set.curves) holes += c.is_hole();
  std::string json = fmt::format(
      "{{\"input\": \"{}\", \"particles\": {}, \"boundary\": {}, \"field\": \"{}\", \"offset\": {}, "
      "\"spacing\": {}, \"nodes\": {}, \"disks\": {}, \"empty_dropped\": {}, \"curves\": {}, \"holes\": {}, "
      "\"open_dropped\": {}, \"points\": {}, "
      "\"area\": {}, "
      "\"detect_s\": {}, \"normals_s\": {}, \"curve_s\": {}",
      input, data.size(), detected.boundary_count,
      co.field == brink::CurveField::rbf    ? "rbf"
      : co.field == brink::CurveField::imls ? "imls"
                                            : "apss",
      set.offset, std::isnan(set.spacing) ? -1.0 : set.spacing, set.nodes_evaluated, set.disks,
      set.empty_dropped, set.curves.size(), holes, set.open_dropped, set.point_count(), set.area(), detect_s,
      normals_s, curve_s);
  if (zalesak) {
    const brink::test::SlottedDisk disk;
    const double reference = disk.area();
    const double symdiff = brink::symmetric_difference_area(set, disk.polygon(1 << 14));
    double sum = 0.0, signed_sum = 0.0, worst = 0.0;
    for (const auto& c : set.curves)
      for (const auto& p : c.points) {
        const double e = disk.distance(p[0], p[1]);
        sum += std::abs(e);
        signed_sum += e;
        worst = std::max(worst, std::abs(e));
      }
    json += fmt::format(
        ", \"reference_area\": {}, \"area_loss_percent\": {}, \"symdiff_percent\": {}, "
        "\"mean_distance_rho\": {}, \"mean_signed_distance_rho\": {}, \"max_distance_rho\": {}",
        reference, 100.0 * (reference - set.area()) / reference, 100.0 * symdiff / reference,
        sum / static_cast<double>(set.point_count()) / co.rho,
        signed_sum / static_cast<double>(set.point_count()) / co.rho, worst / co.rho);
  }
  std::printf("%s}\n", json.c_str());

  brink::SvgOptions svg;
  svg.coordinates = data.coordinates;
  svg.is_boundary = detected.is_boundary;
  if (!curves_out.empty()) brink::write_curves(set, curves_out, svg);
  if (!flags_out.empty()) {
    std::ofstream f(flags_out);
    for (auto b : detected.is_boundary) f << int(b) << '\n';
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const brink::InputError& e) {
    std::fprintf(stderr, "curve_report: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "curve_report: internal error: %s\n", e.what());
    return 2;
  }
}
