// inspect_mesh() against CGAL's own mesh processing on reconstructed surfaces: CGAL builds its
// half-edge Surface_mesh from the same triangles and judges closedness, components, volume, area and
// orientation independently.
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "brink/features.hpp"
#include "brink/surface.hpp"
#include "cgal_soup.hpp"
#include "sampled_solids.hpp"

namespace brink {
namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;

struct CgalView {
  bool is_mesh = false, closed = false, outward = false;
  std::size_t components = 0, vertices = 0, edges = 0, faces = 0;
  double volume = 0.0, area = 0.0;
};

CgalView cgal_view(const SurfaceMesh& m) {
  const test::Soup<Kernel::Point_3> soup = test::cgal_soup<Kernel::Point_3>(m);
  CgalView view;
  view.is_mesh = PMP::is_polygon_soup_a_polygon_mesh(soup.faces);
  if (!view.is_mesh) return view;
  Mesh mesh;
  PMP::polygon_soup_to_polygon_mesh(soup.points, soup.faces, mesh);
  view.closed = CGAL::is_closed(mesh);
  auto component = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:c").first;
  view.components = PMP::connected_components(mesh, component);
  view.vertices = mesh.number_of_vertices();
  view.edges = mesh.number_of_edges();
  view.faces = mesh.number_of_faces();
  view.area = PMP::area(mesh);
  if (view.closed) {
    view.volume = PMP::volume(mesh);
    view.outward = PMP::is_outward_oriented(mesh);
  }
  return view;
}

void expect_same(const SurfaceMesh& mesh) {
  const MeshTopology ours = inspect_mesh(mesh);
  const CgalView cgal = cgal_view(mesh);
  ASSERT_TRUE(cgal.is_mesh);
  EXPECT_EQ(ours.manifold(), cgal.closed);
  EXPECT_TRUE(ours.manifold());
  EXPECT_EQ(ours.components, cgal.components);
  EXPECT_EQ(ours.vertices, cgal.vertices);
  EXPECT_EQ(ours.edges, cgal.edges);
  EXPECT_EQ(ours.triangles, cgal.faces);
  EXPECT_NEAR(ours.area, cgal.area, 1e-9 * ours.area);
  EXPECT_NEAR(std::abs(ours.volume), cgal.volume, 1e-9 * cgal.volume);
  EXPECT_TRUE(cgal.outward);
}

TEST(CgalCrossCheck, PoissonBall) {
  if (!has_feature("open3d")) GTEST_SKIP() << "built without Open3D (BRINK_WITH_OPEN3D=OFF)";
  const test::Solid ball = test::sampled_ball(6.0);
  const auto n = boundary_normals(ball.coordinates, 3, ball.is_boundary, {.rho = 1.5});
  expect_same(reconstruct_surface(ball.coordinates, 3, ball.is_boundary, n,
                                  {.rho = 1.5, .method = SurfaceMethod::poisson}));
}

TEST(CgalCrossCheck, PoissonBox) {
  if (!has_feature("open3d")) GTEST_SKIP() << "built without Open3D (BRINK_WITH_OPEN3D=OFF)";
  const test::Solid box = test::lattice_box(10, 7, 5);
  const auto n = boundary_normals(box.coordinates, 3, box.is_boundary, {.rho = 2.0});
  expect_same(reconstruct_surface(box.coordinates, 3, box.is_boundary, n,
                                  {.rho = 2.0, .method = SurfaceMethod::poisson}));
}

TEST(CgalCrossCheck, ApssBallWithCavity) {
  const test::Solid ball = test::sampled_ball(9.0, 4.5);
  const auto n = boundary_normals(ball.coordinates, 3, ball.is_boundary, {.rho = 1.5});
  expect_same(reconstruct_surface(ball.coordinates, 3, ball.is_boundary, n, {.rho = 1.5}));
}

TEST(CgalCrossCheck, ColorFieldOfTwoDroplets) {
  test::Solid two = test::sampled_ball(4.0);
  const std::size_t n = two.coordinates.size();
  for (std::size_t i = 0; i < n; i += 3)
    two.add(two.coordinates[i] + 20.0, two.coordinates[i + 1], two.coordinates[i + 2], false);
  const SurfaceMesh mesh = colorfield_surface(two.coordinates, 3, {.rho = 1.5});
  expect_same(mesh);
  EXPECT_EQ(inspect_mesh(mesh).components, 2u);
}

}  // namespace
}  // namespace brink
