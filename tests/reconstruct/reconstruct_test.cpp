// brink::reconstruct is the stages it names, called one after the other: the same mesh and curves to
// the bit as detect -> boundary_normals -> reconstruct_surface / reconstruct_curves by hand.
#include "brink/reconstruct.hpp"

#include <gtest/gtest.h>

#include <string>

#include "brink/error.hpp"
#include "brink/features.hpp"
#include "support/shapes.hpp"

namespace brink {
namespace {

constexpr double kRho = 1.5;  // the shapes' spacing is 1

std::vector<std::string> stage_names(const Reconstruction& r) {
  std::vector<std::string> names;
  for (const StageTime& s : r.stages) names.push_back(s.name);
  return names;
}

TEST(Reconstruct, BallIsTheStagesByHand) {
  const std::vector<double> ball = test::lattice_ball(6.0, 1.0, 0.1);
  const MethodResult found = find_boundary(ball, 3, default_options(Method::hpr, kRho));
  const std::vector<double> normals = boundary_normals(ball, 3, found.is_boundary, {.rho = kRho});
  const SurfaceMesh by_hand =
      reconstruct_surface(ball, 3, found.is_boundary, normals, {.rho = kRho, .cell_size = 0.4});

  ReconstructOptions o{.rho = kRho};
  o.cell_size = 0.4 * kRho;
  const Reconstruction r = reconstruct(ball, 3, o);
  EXPECT_EQ(r.mesh.vertices, by_hand.vertices);
  EXPECT_EQ(r.mesh.triangles, by_hand.triangles);
  EXPECT_EQ(r.detection->is_boundary, found.is_boundary);
  EXPECT_EQ(r.normals, normals);
  EXPECT_EQ(r.boundary_count, found.boundary_count);
  EXPECT_EQ(stage_names(r), (std::vector<std::string>{"detect", "normals", "apss", "cleanup"}));
}

// return_normals = false: apss and imls compute the colour field's normals only where their planes
// need them, and the mesh is the one every normal gives, to the bit. With a short normal_h the particle
// below the ball (linked to it within 2 rho, so no droplet) has no neighbour within the normals' reach:
// its normal is zero, and it is the lowest point, so finding it moves the planes' grid (fitted again).
TEST(Reconstruct, NormalsNotReturnedGiveTheSameMesh) {
  std::vector<double> ball = test::lattice_ball(6.0, 1.0, 0.1);
  ball.insert(ball.end(), {0.05, -0.03, -7.75});
  for (const SurfaceKind kind : {SurfaceKind::apss, SurfaceKind::imls}) {
    ReconstructOptions o{.rho = kRho, .normal_h = 0.3 * kRho};
    o.surface = kind;
    const Reconstruction all = reconstruct(ball, 3, o);
    o.return_normals = false;
    const Reconstruction own = reconstruct(ball, 3, o);
    EXPECT_EQ(own.mesh.vertices, all.mesh.vertices);
    EXPECT_EQ(own.mesh.triangles, all.mesh.triangles);
    EXPECT_TRUE(own.normals.empty());
    EXPECT_EQ(all.normals[all.normals.size() - 1], 0.0);  // the lone particle's
    EXPECT_EQ(stage_names(own), stage_names(all));
    // The lone one and the few whose planes say nothing, out of every boundary particle.
    EXPECT_GT(own.surface_stats.colour_field_normals, 0u);
    EXPECT_LT(own.surface_stats.colour_field_normals, own.boundary_count / 10);
    EXPECT_EQ(all.surface_stats.colour_field_normals, 0u);
  }
  // Poisson reads every normal: computed before the surface either way.
  ReconstructOptions p{.rho = kRho, .return_normals = false};
  p.surface = SurfaceKind::poisson;
  if (has_feature("open3d")) {
    EXPECT_FALSE(reconstruct(ball, 3, p).normals.empty());
  }
}

TEST(Reconstruct, GivenFlagsAndNormalsSkipTheirStages) {
  const std::vector<double> ball = test::lattice_ball(5.0, 1.0, 0.1);
  const MethodResult found = find_boundary(ball, 3, default_options(Method::muller, kRho));
  const std::vector<double> normals = boundary_normals(ball, 3, found.is_boundary, {.rho = kRho});
  ReconstructOptions o{.rho = kRho, .is_boundary = found.is_boundary, .normals = normals};
  o.surface = SurfaceKind::imls;
  const Reconstruction r = reconstruct(ball, 3, o);
  EXPECT_FALSE(r.detection.has_value());
  EXPECT_EQ(stage_names(r), (std::vector<std::string>{"imls", "cleanup"}));
  const SurfaceMesh by_hand =
      reconstruct_surface(ball, 3, found.is_boundary, normals, {.rho = kRho, .method = SurfaceMethod::imls});
  EXPECT_EQ(r.mesh.vertices, by_hand.vertices);

  // Any method as the detector: Müller's flags, the same as given above.
  ReconstructOptions m{.rho = kRho, .detector = default_options(Method::muller, kRho)};
  m.surface = SurfaceKind::imls;
  EXPECT_EQ(reconstruct(ball, 3, m).mesh.vertices, by_hand.vertices);
}

TEST(Reconstruct, DiskIsTheCurvesByHand) {
  const std::vector<double> disk = test::lattice_disk(12.0, 1.0, 0.1);
  const MethodResult found = find_boundary(disk, 2, default_options(Method::hpr, kRho));
  const std::vector<double> normals = boundary_normals(disk, 2, found.is_boundary, {.rho = kRho});
  CurveOptions c{.rho = kRho, .field = CurveField::imls};
  c.kernel_radius = 0.8 * kRho;
  const CurveSet by_hand = reconstruct_curves(disk, found.is_boundary, normals, c);

  ReconstructOptions o{.rho = kRho};
  o.curve_field = CurveField::imls;
  o.kernel = 0.8 * kRho;
  const Reconstruction r = reconstruct(disk, 2, o);
  ASSERT_EQ(r.curves.curves.size(), by_hand.curves.size());
  EXPECT_EQ(r.curves.curves[0].points, by_hand.curves[0].points);
  EXPECT_EQ(stage_names(r), (std::vector<std::string>{"detect", "normals", "curves"}));
}

TEST(Reconstruct, ColorFieldRunsNoDetection) {
  const std::vector<double> ball = test::lattice_ball(5.0, 1.0, 0.1);
  ReconstructOptions o{.rho = kRho};
  o.surface = SurfaceKind::colorfield;
  o.iso = 0.4;
  const Reconstruction r = reconstruct(ball, 3, o);
  EXPECT_FALSE(r.detection.has_value());
  EXPECT_TRUE(r.normals.empty());
  EXPECT_EQ(r.mesh.vertices, colorfield_surface(ball, 3, {.rho = kRho, .iso = 0.4}).vertices);
}

// Each option set where it cannot apply is named, never ignored.
TEST(Reconstruct, OptionsThatDoNotApplyAreRefusedByName) {
  const std::vector<double> disk = test::lattice_disk(8.0, 1.0, 0.1);
  const std::vector<double> ball = test::lattice_ball(4.0, 1.0, 0.1);
  const auto refused = [](const std::vector<double>& points, int dim, ReconstructOptions o,
                          const std::string& words) {
    try {
      reconstruct(points, dim, o);
      ADD_FAILURE() << "accepted: " << words;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  ReconstructOptions o{.rho = kRho};
  o.depth = 6;
  refused(disk, 2, o, "depth is for 3D meshes");
  refused(ball, 3, o, "depth is for the poisson surface");
  o = {.rho = kRho, .vertex_normals = true};
  refused(disk, 2, o, "vertex_normals is for 3D meshes");
  o = {.rho = kRho};
  o.curve_field = CurveField::rbf;
  refused(ball, 3, o, "curve_field is for 2D curves");
  o = {.rho = kRho};
  o.surface = SurfaceKind::poisson;
  o.band = 2.0;
  refused(ball, 3, o, "band is for the apss and imls surfaces, not poisson");
  o = {.rho = kRho};
  o.surface = SurfaceKind::colorfield;
  o.recheck_triangles = 1000;
  refused(ball, 3, o, "recheck_triangles is for the apss and imls surfaces, not colorfield");
  o.surface.reset();
  refused(disk, 2, o, "recheck_triangles is for 3D meshes");
  o = {.rho = kRho};
  o.iso = 0.3;
  refused(ball, 3, o, "iso is for the colorfield surface");
  o = {.rho = 0.0};
  refused(ball, 3, o, "rho must be");
  o = {.rho = kRho};
  refused(ball, 4, o, "dim must be 2 or 3");
}

}  // namespace
}  // namespace brink
