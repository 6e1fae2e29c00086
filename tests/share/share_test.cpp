// A frame split by hand into shares with the ghost layer the method asks for gives every owned
// particle the serial run's flag, for HPR and the exact method, in 2D and 3D, whatever the cut.
#include "brink/share.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "brink/error.hpp"
#include "support/shapes.hpp"
#include "support/share_frames.hpp"

namespace brink {
namespace {

struct Case {
  Method method;
  int dim;
};

// The flags of every share's owned particles, put back in frame order.
std::vector<std::uint8_t> joined(const std::vector<test::HandShare>& shares, std::size_t n, int dim,
                                 const std::array<double, 3>& corner, const MethodOptions& options,
                                 std::size_t* ghosts = nullptr) {
  std::vector<std::uint8_t> flags(n, 2);
  ShareFinder finder;
  for (const auto& s : shares) {
    const MethodResult r = finder.run(s.coordinates, s.owned.size(), dim, corner, options);
    EXPECT_EQ(r.is_boundary.size(), s.owned.size());
    EXPECT_EQ(r.particle_count, s.owned.size());
    for (std::size_t i = 0; i < s.owned.size(); ++i) flags[s.owned[i]] = r.is_boundary[i];
    if (ghosts) *ghosts += s.ghost_count;
  }
  return flags;
}

TEST(Share, SharesWithTheirGhostLayerEqualTheSerialRun) {
  for (const Case c :
       {Case{Method::hpr, 2}, Case{Method::hpr, 3}, Case{Method::exact, 2}, Case{Method::exact, 3}}) {
    const std::vector<double> frame = test::share_frame(c.dim);
    const std::size_t n = frame.size() / c.dim;
    const MethodOptions options = default_options(c.method, 1.0, 2);
    const std::vector<std::uint8_t> serial = find_boundary(frame, c.dim, options).is_boundary;
    const auto corner = lower_corner(frame, c.dim);
    const ShareGrid grid(options, c.dim, corner);
    for (const auto& [parts, axis] : {std::pair{2, 0}, std::pair{3, 1}, std::pair{4, c.dim - 1}}) {
      std::size_t ghosts = 0;
      const auto shares = test::split_by_cells(frame, c.dim, grid, parts, axis, grid.ghost().cells);
      EXPECT_EQ(joined(shares, n, c.dim, corner, options, &ghosts), serial)
          << method_name(c.method) << " " << c.dim << "D, " << parts << " shares along axis " << axis;
      EXPECT_GT(ghosts, 0u);
    }
  }
}

TEST(Share, GhostsChosenByDistanceWithTheLayerWidthAlsoSuffice) {
  for (const Case c : {Case{Method::hpr, 3}, Case{Method::exact, 2}}) {
    const std::vector<double> frame = test::share_frame(c.dim);
    const std::size_t n = frame.size() / c.dim;
    const MethodOptions options = default_options(c.method, 1.0, 2);
    const std::vector<std::uint8_t> serial = find_boundary(frame, c.dim, options).is_boundary;
    const auto corner = lower_corner(frame, c.dim);
    const double width = 1.01 * ghost_layer(options).width;
    // Two shares split at x = 0.3: ghosts are the particles within `width` of the owner's half-space.
    std::vector<test::HandShare> shares(2);
    for (int p = 0; p < 2; ++p)
      for (std::size_t i = 0; i < n; ++i) {
        const double x = frame[i * c.dim];
        const bool mine = p == 0 ? x < 0.3 : x >= 0.3;
        if (mine) shares[p].owned.push_back(i);
      }
    for (int p = 0; p < 2; ++p) {
      for (std::size_t i : shares[p].owned)
        shares[p].coordinates.insert(shares[p].coordinates.end(), frame.begin() + i * c.dim,
                                     frame.begin() + (i + 1) * c.dim);
      for (std::size_t i = 0; i < n; ++i) {
        const double x = frame[i * c.dim];
        const bool ghost = p == 0 ? (x >= 0.3 && x < 0.3 + width) : (x < 0.3 && x >= 0.3 - width);
        if (ghost)
          shares[p].coordinates.insert(shares[p].coordinates.end(), frame.begin() + i * c.dim,
                                       frame.begin() + (i + 1) * c.dim);
      }
    }
    EXPECT_EQ(joined(shares, n, c.dim, corner, options), serial)
        << method_name(c.method) << " " << c.dim << "D";
  }
}

TEST(Share, AnUnjitteredLatticeWithTiesAtCellFacesStillMatches) {
  // Spacing 0.1 = rho: lattice planes fall on cell faces up to rounding, and the exact method's Voronoi
  // vertices sit exactly at rho.
  const std::vector<double> frame = test::lattice_ball(0.9, 0.1, 0.0, 0.3);
  const std::size_t n = frame.size() / 3;
  for (Method m : {Method::hpr, Method::exact}) {
    const MethodOptions options = default_options(m, 0.1, 2);
    const std::vector<std::uint8_t> serial = find_boundary(frame, 3, options).is_boundary;
    const auto corner = lower_corner(frame, 3);
    const ShareGrid grid(options, 3, corner);
    for (int parts : {2, 4}) {
      const auto shares = test::split_by_cells(frame, 3, grid, parts, 2, grid.ghost().cells);
      EXPECT_EQ(joined(shares, n, 3, corner, options), serial) << method_name(m) << " " << parts;
    }
  }
}

TEST(Share, WithoutGhostsTheCutFacesComeOutAsBoundary) {
  // The check above can fail: with no ghost layer the shares see the cut as a free surface.
  const std::vector<double> frame = test::share_frame(3);
  const MethodOptions options = default_options(Method::hpr, 1.0, 2);
  const auto corner = lower_corner(frame, 3);
  const auto shares = test::split_by_cells(frame, 3, ShareGrid(options, 3, corner), 2, 0, 0);
  const std::vector<std::uint8_t> serial = find_boundary(frame, 3, options).is_boundary;
  const auto split = joined(shares, frame.size() / 3, 3, corner, options);
  std::size_t more = 0;
  for (std::size_t i = 0; i < serial.size(); ++i) more += split[i] > serial[i];
  EXPECT_GT(more, 20u);
}

TEST(Share, GhostLayersFollowFromTheMethod) {
  const GhostLayer hpr = ghost_layer(default_options(Method::hpr, 0.5));
  EXPECT_EQ(hpr.cells, 5);  // a 4 rho visibility ball seen from up to 4 rho away: 8 rho = 4 cells, + 1
  EXPECT_DOUBLE_EQ(hpr.cell_edge, 1.0);
  EXPECT_DOUBLE_EQ(hpr.width, 6.0);
  EXPECT_EQ(ghost_layer(default_options(Method::exact, 0.5)).cells, 1);
  EXPECT_EQ(ghost_layer(DetectOptions{.rho = 1.0, .visibility_radius = 3.0}).cells, 4);
  EXPECT_EQ(ghost_layer(DetectOptions{.rho = 1.0, .visibility_radius = 6.5}).cells, 7);
  EXPECT_THROW(ghost_layer(default_options(Method::muller, 1.0)), InputError);
  EXPECT_THROW(ghost_layer(DetectOptions{.rho = -1.0}), InputError);
}

TEST(Share, RefusesACornerAboveAParticleAndTooManyOwned) {
  const std::vector<double> c = test::lattice_disk(3.0, 1.0);
  const auto corner = lower_corner(c, 2);
  EXPECT_EQ(corner[0], -3.0);
  EXPECT_EQ(corner[1], -3.0);
  for (Method m : {Method::hpr, Method::exact}) {
    const MethodOptions o = default_options(m, 1.0);
    EXPECT_THROW(find_boundary_share(c, c.size() / 2 + 1, 2, corner, o), InputError);
    try {
      find_boundary_share(c, 3, 2, {corner[0] + 0.5, corner[1], 0.0}, o);
      ADD_FAILURE() << "a corner above a particle was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("lower corner"), std::string::npos) << e.what();
    }
    EXPECT_THROW(find_boundary_share(c, 3, 2, {NAN, 0.0, 0.0}, o), InputError);
    EXPECT_THROW(find_boundary_share(c, 3, 2, corner, default_options(Method::he, 1.0)), InputError);
    // No owned particles: no flags, no error.
    EXPECT_TRUE(find_boundary_share(c, 0, 2, corner, o).is_boundary.empty());
  }
}

}  // namespace
}  // namespace brink
