// remove_slivers on marching tetrahedra's own meshes of analytic fields: the mesh does not depend on
// the thread count when it runs in blocks, and cycles of three edges round a tunnel or a neck thinner
// than the grid are cut, so that the slivers in them go and the components are balls.
#include "surface/sliver_removal.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "brink/surface.hpp"
#include "surface/block_field.hpp"
#include "surface/crossing_guard.hpp"
#include "surface/cycle_cut.hpp"
#include "surface/edit_mesh.hpp"
#include "surface/marching_tetrahedra.hpp"
#include "surface/mesh_repair.hpp"
#include "surface/triangle_quality.hpp"

namespace brink {
namespace {

using Field = std::function<double(const Vec<3>&)>;

// Marching tetrahedra's mesh of {f = 0} (f a signed distance, negative inside) over the blocks of
// [-24, 24)^3 cells of `cell`, before the removal. The contouring faces from values above the level
// to those below, so it gets -f.
SurfaceMesh raw_contour(const Field& f, double cell, std::vector<std::uint8_t>* close = nullptr) {
  std::vector<CellCoord<3>> blocks;
  for (std::int64_t z = -3; z < 3; ++z)
    for (std::int64_t y = -3; y < 3; ++y)
      for (std::int64_t x = -3; x < 3; ++x) blocks.push_back({x, y, z});
  surface::BlockField field(Vec<3>{0.0, 0.0, 0.0}, cell, std::move(blocks), -1.0);
  field.fill(1, [&](const Vec<3>& p) { return -f(p); });
  return surface::contour_unrefined(field, 0.0, 1, close);
}

surface::SliverOptions contour_options(double cell, double block, int threads) {
  return {.short_edge = surface::kContourShortEdge * cell,
          .needle_edge = surface::kContourNeedleEdge * cell,
          .max_offset = surface::kContourMaxOffset * cell,
          .tunnel_perimeter = surface::kContourTunnelPerimeter * cell,
          .block = block,
          .threads = threads};
}

// Closed, manifold, one component of genus 0.
void expect_one_closed_ball(const MeshTopology& t) {
  EXPECT_TRUE(t.watertight());
  EXPECT_EQ(t.components, 1u);
  EXPECT_EQ(t.euler_characteristic, 2);
}

double length(const Vec<3>& p) {
  return std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
}

// A ball of radius 15 with ripples, at a cell of 1.03 so that the level passes near grid vertices
// everywhere: thousands of slivers.
double rippled_ball(const Vec<3>& p) {
  return length(p) - 15.0 - 0.8 * std::sin(0.7 * p[0]) * std::sin(0.6 * p[1]) * std::sin(0.5 * p[2]);
}

// In cubes of 8 cells, 1, 2, 3 and 7 threads give the same mesh (also where the handle search, the
// crossing test and the crease's collapses run, which are sequential).
void expect_same_mesh_for_any_thread_count(const SurfaceMesh& raw, double cell) {
  SurfaceMesh one = raw;
  surface::remove_slivers(one, contour_options(cell, 8.0 * cell, 1));
  for (const int threads : {2, 3, 7}) {
    SurfaceMesh m = raw;
    surface::remove_slivers(m, contour_options(cell, 8.0 * cell, threads));
    EXPECT_EQ(m.triangles, one.triangles) << threads << " threads";
    EXPECT_EQ(m.vertices, one.vertices) << threads << " threads";
  }
}

TEST(SliverRemoval, ThreadCountDoesNotChangeTheMesh) {
  const double cell = 1.03;
  const SurfaceMesh raw = raw_contour(rippled_ball, cell);
  ASSERT_GT(raw.triangle_count(), 10000u);
  ASSERT_LT(inspect_mesh(raw, {.self_intersections = false}).min_angle_degrees, 1.0);
  // Blocks of 8 cells: the ball spans about 4 on each axis, and edits reach across their faces.
  SurfaceMesh one = raw;
  const surface::SliverStats stats = surface::remove_slivers(one, contour_options(cell, 8.0 * cell, 1));
  EXPECT_GT(stats.collapsed, 1000u);
  EXPECT_GT(stats.deferred, 0u);  // the sequential pass after the blocks had work
  const MeshTopology t = inspect_mesh(one);
  EXPECT_TRUE(t.watertight());
  EXPECT_EQ(t.euler_characteristic, 2);
  EXPECT_GE(t.min_angle_degrees, 5.0);
  for (const int threads : {2, 3, 7}) {
    SurfaceMesh m = raw;
    const surface::SliverStats s = surface::remove_slivers(m, contour_options(cell, 8.0 * cell, threads));
    EXPECT_EQ(m.triangles, one.triangles) << threads << " threads";
    EXPECT_EQ(m.vertices, one.vertices) << threads << " threads";
    EXPECT_EQ(s.collapsed, stats.collapsed);
    EXPECT_EQ(s.flipped, stats.flipped);
  }
  // In one block (all edits one after another) the same checks hold; the mesh may differ.
  SurfaceMesh sequential = raw;
  surface::remove_slivers(sequential, contour_options(cell, 0.0, 2));
  const MeshTopology q = inspect_mesh(sequential);
  EXPECT_TRUE(q.watertight());
  EXPECT_EQ(q.euler_characteristic, 2);
  EXPECT_GE(q.min_angle_degrees, 5.0);
}

// A ball of radius 12 drilled through along z by a hole of radius `hole` (in cells of 1) round a
// column of grid vertices: at a few hundredths of a cell the hole's rings of crossings are edges to
// collapse, which leave three-edge cycles (the mesh has a handle) that the link condition keeps, and
// slivers in them; cutting them closes the hole, and the ball has Euler characteristic 2.
double drilled_ball(const Vec<3>& p, double hole) {
  return std::max(length(p) - 12.0, hole - std::sqrt(p[0] * p[0] + p[1] * p[1]));
}

TEST(SliverRemoval, TunnelThinnerThanTheGridCloses) {
  const double cell = 1.0;
  for (const double hole : {0.03, 0.05}) {
    SCOPED_TRACE(hole);
    const SurfaceMesh raw = raw_contour([&](const Vec<3>& p) { return drilled_ball(p, hole); }, cell);
    ASSERT_EQ(inspect_mesh(raw, {.self_intersections = false}).euler_characteristic, 0);  // a handle
    SurfaceMesh kept = raw, cut = raw;
    surface::SliverOptions no_cut = contour_options(cell, 0.0, 1);
    no_cut.tunnel_perimeter = 0.0;
    surface::remove_slivers(kept, no_cut);
    EXPECT_EQ(inspect_mesh(kept, {.self_intersections = false}).euler_characteristic, 0);
    const surface::SliverStats stats = surface::remove_slivers(cut, contour_options(cell, 0.0, 1));
    EXPECT_GT(stats.cut, 0u);
    const MeshTopology t = inspect_mesh(cut);
    expect_one_closed_ball(t);
    EXPECT_GE(t.min_angle_degrees, 5.0);
    EXPECT_NEAR(t.volume, 4.0 / 3.0 * M_PI * 12.0 * 12.0 * 12.0, 0.02 * 7238.0);
  }
}

// Two balls of radius 8 joined by a neck of radius `neck` cells along a column of grid vertices (x):
// at a few hundredths of a cell it is a tube of edges to collapse, down to three-edge cycles. Parting
// it would give the one body two surfaces (a particle cluster must keep one), so the cycles are widened
// across the neck instead: one component of genus 0, its slivers gone.
double necked_balls(const Vec<3>& p, double neck) {
  const double a = length({p[0] - 9.0, p[1], p[2]}) - 8.0, b = length({p[0] + 9.0, p[1], p[2]}) - 8.0;
  const double bar = std::sqrt(p[1] * p[1] + p[2] * p[2]) - neck;
  return std::min({a, b, std::max(bar, std::abs(p[0]) - 9.0)});
}

TEST(SliverRemoval, NeckThinnerThanTheGridStaysOneComponent) {
  const double cell = 1.0;
  for (const double neck : {0.03, 0.05}) {
    SCOPED_TRACE(neck);
    const SurfaceMesh raw = raw_contour([&](const Vec<3>& p) { return necked_balls(p, neck); }, cell);
    const MeshTopology before = inspect_mesh(raw, {.self_intersections = false});
    ASSERT_EQ(before.components, 1u);
    ASSERT_EQ(before.euler_characteristic, 2);
    SurfaceMesh cut = raw;
    const surface::SliverStats stats = surface::remove_slivers(cut, contour_options(cell, 0.0, 1));
    EXPECT_GT(stats.widened, 0u);
    const MeshTopology t = inspect_mesh(cut);
    EXPECT_TRUE(t.watertight());
    EXPECT_EQ(t.self_intersecting_pairs, 0);
    EXPECT_GE(t.min_angle_degrees, 5.0);
    EXPECT_EQ(t.components, 1u);
    EXPECT_EQ(t.euler_characteristic, 2);
  }
}

// A tunnel a few edges round (more than three): a hole of radius 0.6 to 0.75 cells through the ball,
// off the grid's vertices, is about 4 cells round after the collapses; the search for short cycles
// beyond three edges finds it and closes it (Euler 0 -> 2). A hole of 1.4 cells is more than 7.2
// cells round, resolved by the grid: it stays.
TEST(SliverRemoval, TunnelOfSeveralEdgesCloses) {
  const double cell = 1.0;
  for (const double hole : {0.6, 0.75, 1.4}) {
    SCOPED_TRACE(hole);
    const auto f = [&](const Vec<3>& p) { return drilled_ball({p[0] - 0.37, p[1] - 0.21, p[2]}, hole); };
    const SurfaceMesh raw = raw_contour(f, cell);
    ASSERT_EQ(inspect_mesh(raw, {.self_intersections = false}).euler_characteristic, 0);
    SurfaceMesh cut = raw;
    const surface::SliverStats stats = surface::remove_slivers(cut, contour_options(cell, 0.0, 1));
    const MeshTopology t = inspect_mesh(cut);
    EXPECT_TRUE(t.watertight());
    EXPECT_EQ(t.components, 1u);
    EXPECT_EQ(t.self_intersecting_pairs, 0);
    EXPECT_GE(t.min_angle_degrees, 5.0);
    expect_same_mesh_for_any_thread_count(raw, cell);
    if (hole < 1.0) {
      EXPECT_GT(stats.cut, 0u);
      EXPECT_EQ(t.euler_characteristic, 2);
      EXPECT_NEAR(t.volume, 4.0 / 3.0 * M_PI * 12.0 * 12.0 * 12.0, 0.02 * 7238.0);
    } else {
      EXPECT_EQ(stats.cut, 0u);
      EXPECT_EQ(t.euler_characteristic, 0);
    }
  }
}

// Three such tunnels far apart (along z, x and a diagonal): the disk searches that never meet
// themselves clear the sources near theirs (cycle_cut.cpp), and every tunnel is still found and
// closed (Euler -4 -> 2).
TEST(SliverRemoval, TunnelsFarApartAllClose) {
  const double cell = 1.0;
  const auto off_axis = [](const Vec<3>& p, const Vec<3>& at, const Vec<3>& axis) {
    const Vec<3> d = p - at;
    const Vec<3> across = d - dot(d, axis) * axis;
    return length(across);
  };
  const Vec<3> diagonal = (1.0 / std::sqrt(3.0)) * Vec<3>{1.0, 1.0, 1.0};
  const auto f = [&](const Vec<3>& p) {
    return std::max({length(p) - 12.0, 0.7 - off_axis(p, {-6.37, 0.21, 0.0}, {0.0, 0.0, 1.0}),
                     0.65 - off_axis(p, {0.0, 6.43, 0.17}, {1.0, 0.0, 0.0}),
                     0.7 - off_axis(p, {4.11, -4.83, 0.73}, diagonal)});
  };
  const SurfaceMesh raw = raw_contour(f, cell);
  ASSERT_EQ(inspect_mesh(raw, {.self_intersections = false}).euler_characteristic, -4);
  SurfaceMesh cut = raw;
  const surface::SliverStats stats = surface::remove_slivers(cut, contour_options(cell, 0.0, 1));
  EXPECT_GE(stats.cut, 3u);
  expect_one_closed_ball(inspect_mesh(cut));
  expect_same_mesh_for_any_thread_count(raw, cell);
}

// The disk search itself, from every vertex of a drilled ball (not only near its bends, so that the
// disks that never meet themselves, far from the tunnel, clear the most sources): the tunnel is still
// found and cut once (Euler 0 -> 2).
TEST(SliverRemoval, DiskSearchesFromEverySourceFindTheTunnel) {
  const double cell = 1.0;
  for (const double hole : {0.6, 0.75}) {
    SCOPED_TRACE(hole);
    const auto f = [&](const Vec<3>& p) { return drilled_ball({p[0] - 0.37, p[1] - 0.21, p[2]}, hole); };
    SurfaceMesh mesh = raw_contour(f, cell);
    surface::SliverOptions no_cut = contour_options(cell, 0.0, 1);
    no_cut.tunnel_perimeter = 0.0;
    surface::remove_slivers(mesh, no_cut);  // the slivers gone, the tunnel kept
    ASSERT_EQ(inspect_mesh(mesh, {.self_intersections = false}).euler_characteristic, 0);
    surface::EditMesh edit(mesh, 1);
    std::vector<std::uint32_t> owner(mesh.vertex_count(), 0), sources(mesh.vertex_count()),
        component(mesh.vertex_count(), 0), caps;
    for (std::uint32_t v = 0; v < sources.size(); ++v) sources[v] = v;
    surface::CrossingGuard guard(edit, cell);
    surface::CycleCutter cutter(edit, owner, guard);
    std::vector<long long> euler = {0};
    const double perimeter = 1.6 * surface::kContourTunnelPerimeter * cell;
    EXPECT_EQ(cutter.cut_tunnels(sources, component, euler, perimeter, caps), 1u);
    EXPECT_EQ(euler[0], 2);
    edit.compact();
    surface::remove_unused_vertices(mesh);
    expect_one_closed_ball(inspect_mesh(mesh));
  }
}

// A box with sharp edges, turned against the grid: marching tetrahedra leaves needles whose short
// edge crosses an edge of the box, where collapsing to either end or the midpoint moves a new
// triangle's plane by more than max_offset. They go (every angle 5 degrees or more), and the crease
// stays: every vertex within max_offset (0.04 cells) of the box plus what the contour itself is off.
double turned_box(const Vec<3>& p, double turn) {
  const double c = std::cos(turn), s = std::sin(turn);
  const double x = c * p[0] - s * p[1], y = s * p[0] + c * p[1], z = c * p[2] - s * y * 0.3;
  return std::max({std::abs(x) - 9.3, std::abs(y) - 7.1, std::abs(z) - 5.7});
}

TEST(SliverRemoval, NeedleAtACreaseGoes) {
  const double cell = 1.0;
  for (const double turn : {0.31, 0.52, 0.77}) {
    SCOPED_TRACE(turn);
    const auto f = [&](const Vec<3>& p) { return turned_box(p, turn); };
    const SurfaceMesh raw = raw_contour(f, cell);
    double raw_off = 0.0;
    for (std::size_t v = 0; v < raw.vertex_count(); ++v)
      raw_off = std::max(
          raw_off, std::abs(f({raw.vertices[3 * v], raw.vertices[3 * v + 1], raw.vertices[3 * v + 2]})));
    SurfaceMesh m = raw;
    const surface::SliverStats stats = surface::remove_slivers(m, contour_options(cell, 8.0, 1));
    EXPECT_GT(stats.creased, 0u);
    const MeshTopology t = inspect_mesh(m);
    EXPECT_TRUE(t.watertight());
    EXPECT_EQ(t.euler_characteristic, 2);
    EXPECT_GE(t.min_angle_degrees, 5.0);
    double off = 0.0;
    for (std::size_t v = 0; v < m.vertex_count(); ++v)
      off = std::max(off, std::abs(f({m.vertices[3 * v], m.vertices[3 * v + 1], m.vertices[3 * v + 2]})));
    EXPECT_LE(off, raw_off + surface::kContourMaxOffset * cell + 1e-9);
    expect_same_mesh_for_any_thread_count(raw, cell);
  }
}

// A film a few tenths of a cell thick (a lens in a disk of radius 19, rippled and tilted against the
// grid): its two sheets lie closer than the collapses move the surface, so edits done unchecked push
// one through the other or fold it (CGAL counts the pairs). The removal finds those places and starts
// again with the edits there checked: no pair, closed and manifold, the same for any thread count.
// (Slivers stay either way: the film is thinner than the grid resolves.)
double film(const Vec<3>& p, double thickness, double cell) {
  const double r2 = p[0] * p[0] + p[1] * p[1];
  const double mid = 0.3 * p[0] + 0.2 * p[1] + 1.5 * std::sin(0.3 * p[0]) * std::sin(0.25 * p[1]);
  return std::max(std::abs(p[2] - mid) - thickness * cell * (1.0 - r2 / 400.0) - 0.02, std::sqrt(r2) - 19.0);
}

TEST(SliverRemoval, FilmsSheetsDoNotCrossOnceRechecked) {
  long long unchecked_pairs = 0;
  for (const double cell : {1.0, 1.03, 1.11})
    for (const double thickness : {0.15, 0.3}) {
      SCOPED_TRACE(testing::Message() << "cell " << cell << ", thickness " << thickness);
      std::vector<std::uint8_t> close;
      const SurfaceMesh raw =
          raw_contour([&](const Vec<3>& p) { return film(p, thickness, cell); }, cell, &close);
      ASSERT_EQ(close.size(), raw.vertex_count());
      ASSERT_EQ(surface::self_intersecting_pairs(raw), 0);
      surface::SliverOptions options = contour_options(cell, 8.0 * cell, 1);
      options.close_sheets = close;
      options.recheck_triangles = 0;
      SurfaceMesh unchecked = raw;
      surface::remove_slivers(unchecked, options);
      const long long before = surface::self_intersecting_pairs(unchecked);
      unchecked_pairs += before;
      options.recheck_triangles = surface::kMostRecheckedTriangles;
      SurfaceMesh m = raw;
      const surface::SliverStats stats = surface::remove_slivers(m, options);
      EXPECT_EQ(stats.checked, before > 0);
      // Over its limit of triangles a mesh is not rechecked: the unchecked removal's mesh.
      options.recheck_triangles = raw.triangle_count() - 1;
      SurfaceMesh over = raw;
      EXPECT_FALSE(surface::remove_slivers(over, options).checked);
      EXPECT_EQ(over.triangles, unchecked.triangles);
      options.recheck_triangles = surface::kMostRecheckedTriangles;
      EXPECT_EQ(surface::self_intersecting_pairs(m), 0);
      EXPECT_TRUE(surface::closed_manifold(m));

      for (const int threads : {2, 3}) {
        SurfaceMesh t = raw;
        options.threads = threads;
        surface::remove_slivers(t, options);
        EXPECT_EQ(t.triangles, m.triangles) << threads << " threads";
        EXPECT_EQ(t.vertices, m.vertices) << threads << " threads";
      }
    }
  EXPECT_GT(unchecked_pairs, 20);  // the case the checks are for: without them the sheets cross
}

// The marks: two crossings on consecutive edges of one line, so each marked vertex has a marked one
// within kCloseSheets cells (along a line up to sqrt 3 cells long); on the film nearly all across its
// middle (the other sheet), on a ball 30 cells across only where a line grazes it (under 1 %).
TEST(SliverRemoval, CloseSheetsMarksAFilmNotABall) {
  const double cell = 1.03;
  auto partners = [&](const SurfaceMesh& raw, const std::vector<std::uint8_t>& close, const Field& side) {
    std::vector<std::size_t> marked;
    for (std::size_t v = 0; v < close.size(); ++v)
      if (close[v]) marked.push_back(v);
    const auto at = [&](std::size_t v) {
      return Vec<3>{raw.vertices[3 * v], raw.vertices[3 * v + 1], raw.vertices[3 * v + 2]};
    };
    std::size_t near = 0, across = 0;
    for (const std::size_t v : marked) {
      bool found = false, other_side = false;
      for (const std::size_t u : marked) {
        const Vec<3> p = at(v), q = at(u), d = {q[0] - p[0], q[1] - p[1], q[2] - p[2]};
        if (u == v || !(length(d) < surface::kCloseSheets * cell * 2.0)) continue;
        found = true;
        other_side = other_side || side(p) * side(q) < 0.0;
      }
      near += found, across += other_side;
    }
    return std::array<std::size_t, 3>{marked.size(), near, across};
  };
  std::vector<std::uint8_t> close;
  const SurfaceMesh ball = raw_contour(rippled_ball, cell, &close);
  const auto b = partners(ball, close, [](const Vec<3>&) { return 1.0; });
  EXPECT_LT(b[0], ball.vertex_count() / 100);
  EXPECT_EQ(b[1], b[0]);
  const SurfaceMesh raw = raw_contour([&](const Vec<3>& p) { return film(p, 0.3, cell); }, cell, &close);
  const auto f = partners(raw, close, [](const Vec<3>& p) {  // which side of the film's middle
    return p[2] - (0.3 * p[0] + 0.2 * p[1] + 1.5 * std::sin(0.3 * p[0]) * std::sin(0.25 * p[1]));
  });
  EXPECT_GT(f[0], raw.vertex_count() / 10);
  EXPECT_EQ(f[1], f[0]);
  EXPECT_GT(f[2], f[0] * 9 / 10);
}

}  // namespace
}  // namespace brink
