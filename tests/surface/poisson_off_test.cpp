// brink built without Open3D (BRINK_WITH_OPEN3D=OFF; reconstruct_test.cpp runs otherwise): Screened
// Poisson is an InputError saying what is missing and how to get it, and the band surfaces, which need
// no Open3D, still close the same ball.
#include <gtest/gtest.h>

#include <string>

#include "brink/error.hpp"
#include "brink/features.hpp"
#include "brink/surface.hpp"
#include "sampled_solids.hpp"

namespace brink {
namespace {

TEST(PoissonOff, ScreenedPoissonSaysOpen3DIsMissing) {
  EXPECT_FALSE(has_feature("open3d"));
  const test::Solid ball = test::sampled_ball(6.0);
  const auto n = boundary_normals(ball.coordinates, 3, ball.is_boundary, {.rho = 1.5});
  try {
    reconstruct_surface(ball.coordinates, 3, ball.is_boundary, n,
                        {.rho = 1.5, .method = SurfaceMethod::poisson});
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "surface: Screened Poisson: this brink was built without Open3D (Screened Poisson surfaces, "
                 "--surface poisson): rebuild with libopen3d-dev installed (BRINK_WITH_OPEN3D=ON)");
  }
  const MeshTopology apss =
      inspect_mesh(reconstruct_surface(ball.coordinates, 3, ball.is_boundary, n, {.rho = 1.5}));
  EXPECT_TRUE(apss.manifold());
  EXPECT_EQ(apss.components, 1u);
}

}  // namespace
}  // namespace brink
