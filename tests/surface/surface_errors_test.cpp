// Input that bounds no surface: each call throws InputError with a message naming what is wrong.
#include <gtest/gtest.h>

#include <string>

#include "brink/error.hpp"
#include "brink/surface.hpp"
#include "sampled_solids.hpp"

namespace brink {
namespace {

void expect_input_error(const test::Solid& s, const std::vector<double>& normals, const SurfaceOptions& o,
                        const char* words, int dim = 3) {
  try {
    reconstruct_surface(s.coordinates, dim, s.is_boundary, normals, o);
    ADD_FAILURE() << "no error for " << words;
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(words), std::string::npos) << what;
    EXPECT_EQ(what.rfind("surface: ", 0), 0u) << what;
  }
}

std::vector<double> normals_of(const test::Solid& s) {
  return boundary_normals(s.coordinates, 3, s.is_boundary, {.rho = 2.0});
}

TEST(SurfaceErrors, OptionsAndSizes) {
  const test::Solid box = test::lattice_box(6, 6, 6);
  const std::vector<double> n = normals_of(box);
  expect_input_error(box, n, {.rho = 0.0}, "rho");
  expect_input_error(box, n, {.rho = 2.0, .depth = 15}, "depth");
  expect_input_error(box, n, {.rho = 2.0, .cell_size = -1.0}, "cell_size");
  expect_input_error(box, std::vector<double>(6), {.rho = 2.0}, "normal components");
  test::Solid short_flags = box;
  short_flags.is_boundary.pop_back();
  expect_input_error(short_flags, n, {.rho = 2.0}, "boundary flags");
  expect_input_error(box, n, {.rho = 2.0}, "3D particles", 2);
}

TEST(SurfaceErrors, TooFewBoundaryParticles) {
  test::Solid box = test::lattice_box(6, 6, 6);
  int kept = 0;
  for (auto& f : box.is_boundary)
    if (f && ++kept > 5) f = 0;
  expect_input_error(box, normals_of(box), {.rho = 2.0}, "too few boundary particles");
}

TEST(SurfaceErrors, EveryParticleOnTheBoundary) {
  test::Solid box = test::lattice_box(4, 4, 4);
  std::fill(box.is_boundary.begin(), box.is_boundary.end(), 1);
  expect_input_error(box, normals_of(box), {.rho = 2.0}, "all 64 particles are boundary particles");
}

// A flat patch (its rim flagged, normals in its plane) and a line of particles bound no volume.
TEST(SurfaceErrors, FlatAndCollinearSets) {
  test::Solid patch;
  for (int y = 0; y < 12; ++y)
    for (int x = 0; x < 12; ++x) patch.add(x, y, 3.0, x == 0 || y == 0 || x == 11 || y == 11);
  expect_input_error(patch, normals_of(patch), {.rho = 2.0}, "lie on one plane or line");
  test::Solid line;
  for (int i = 0; i < 40; ++i) line.add(0.5 * i, 0.25 * i, -i, i < 10 || i > 29);
  expect_input_error(line, normals_of(line), {.rho = 2.0}, "lie on one plane or line");
}

TEST(SurfaceErrors, ColorFieldOptions) {
  const test::Solid box = test::lattice_box(4, 4, 4);
  EXPECT_THROW(colorfield_surface(box.coordinates, 3, {.rho = 0.0}), InputError);
  EXPECT_THROW(colorfield_surface(box.coordinates, 3, {.rho = 1.0, .iso = 1.0}), InputError);
  EXPECT_THROW(colorfield_surface(box.coordinates, 2, {.rho = 1.0}), InputError);
  EXPECT_THROW(colorfield_surface({}, 3, {.rho = 1.0}), InputError);
}

}  // namespace
}  // namespace brink
