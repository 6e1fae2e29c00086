// Droplets: clusters of a few particles (linked within 2 rho, SPH's kernel support at rho = h) apart
// from the rest of the fluid. Too few boundary particles for the band's fits (one particle gets a normal
// pointing away from a neighbour 2 rho off, and its plane comes out as an open cap that the cleanup
// drops), so each is wrapped instead in its convex hull grown by a half thickness: a convex solid, so
// one closed component of genus 0 holding every particle of the droplet.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "spatial/grid.hpp"
#include "spatial/vec.hpp"

namespace brink::surface {

// Clusters of at most this many particles are droplets. A random walk of 20 particles with steps of
// 0.6 to 1.6 rho (scripts/surfaces/splash.py) still often came out of the fits in several pieces or with
// a handle.
constexpr std::size_t kDropletMaxParticles = 20;

// The droplets among the particles of `grid` (cells of any size; rho is quickest): each a list of input
// indices, ascending, the droplets in the order of their smallest index. A cluster holds a boundary
// particle (is_boundary by input index) or it is not searched. Deterministic.
std::vector<std::vector<std::uint32_t>> find_droplets(const SparseGrid<3>& grid,
                                                      std::span<const std::uint8_t> is_boundary, double rho);

// The signed distance to the union of the droplets' grown hulls: distance to the nearest hull minus
// `half`, NaN farther than `band` from every hull.
class DropletField {
 public:
  // Each droplet's points (any frame; the field's x in the same one).
  DropletField(const std::vector<std::vector<Vec<3>>>& droplets, double half, double band);

  bool empty() const { return hulls_.empty(); }
  double operator()(const Vec<3>& x) const;
  // The droplets within `band` of the box [lo, hi], for one block of the grid.
  class Local {
   public:
    double operator()(const Vec<3>& x) const;

   private:
    friend class DropletField;
    const DropletField* field_ = nullptr;
    std::vector<std::uint32_t> hulls_;
  };
  Local local(const Vec<3>& lo, const Vec<3>& hi) const;
  // The box around each hull, grown by the band: where blocks of the grid must be.
  void boxes(std::vector<Vec<3>>& lo, std::vector<Vec<3>>& hi) const;

 private:
  struct Hull {
    std::vector<Vec<3>> points;
    std::vector<std::uint32_t> facets;  // triangles, 3 point indices each; none when the points are collinear
    Vec<3> lo, hi;                      // the points' box
    bool solid = false;                 // not all on one plane: x inside is at distance 0
  };
  double distance(const Hull& hull, const Vec<3>& x) const;
  double value(const std::uint32_t* first, const std::uint32_t* last, const Vec<3>& x) const;

  std::vector<Hull> hulls_;
  // The hulls' box centres, so that a block finds the hulls near it without visiting every one (a
  // large splash has tens of thousands); the largest half diagonal of a box.
  SparseGrid<3> centres_;
  double reach_ = 0.0;
  double half_, band_;
};

}  // namespace brink::surface
