// Particle volumes whose surface is known exactly, with their boundary particles flagged: balls (with
// a spherical cavity or not) whose boundary particles lie on the spheres, a torus, lattice boxes and a
// cylinder; and the surface brink reconstructs from them.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "brink/normals.hpp"
#include "brink/surface.hpp"

namespace brink::test {

struct Solid {
  std::vector<double> coordinates;
  std::vector<std::uint8_t> is_boundary;
  void add(double x, double y, double z, bool boundary) {
    coordinates.insert(coordinates.end(), {x, y, z});
    is_boundary.push_back(boundary);
  }
};

// Fibonacci points on the sphere of radius r at spacing about `spacing`, flagged.
inline void add_sphere(Solid& s, double r, double spacing) {
  const int n = static_cast<int>(std::round(4.0 * M_PI * r * r / (spacing * spacing)));
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / n, q = std::sqrt(1.0 - z * z);
    s.add(r * q * std::cos(golden * i), r * q * std::sin(golden * i), r * z, true);
  }
}

// The ball of radius r (minus the ball of radius hole) filled with a unit lattice jittered by
// +-0.25, interior particles at least half a spacing from the spheres, which carry the boundary
// particles.
inline Solid sampled_ball(double r, double hole = 0.0) {
  Solid s;
  add_sphere(s, r, 1.0);
  if (hole > 0.0) add_sphere(s, hole, 1.0);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> jitter(-0.25, 0.25);
  const int m = static_cast<int>(std::ceil(r));
  for (int i = -m; i <= m; ++i)
    for (int j = -m; j <= m; ++j)
      for (int k = -m; k <= m; ++k) {
        const double x = i + jitter(rng), y = j + jitter(rng), z = k + jitter(rng);
        const double d = std::sqrt(x * x + y * y + z * z);
        if (d < r - 0.5 && (hole <= 0.0 || d > hole + 0.5)) s.add(x, y, z, false);
      }
  return s;
}

// The solid torus of tube radius r around the circle of radius big in the xy plane: boundary
// particles on its surface at spacing about 1 (rings of the tube; closer on the inner side), interior a unit
// lattice jittered by +-0.25 at least half a spacing inside.
inline Solid sampled_torus(double big, double r) {
  Solid s;
  const int around = static_cast<int>(std::round(2.0 * M_PI * big));
  const int rings = static_cast<int>(std::round(2.0 * M_PI * r));
  for (int i = 0; i < around; ++i)
    for (int j = 0; j < rings; ++j) {
      // Each ring turned by half a step from the last, so that the points do not line up.
      const double u = 2.0 * M_PI * i / around, v = 2.0 * M_PI * (j + 0.5 * (i % 2)) / rings;
      const double radial = big + r * std::cos(v);  // closer on the inner side
      s.add(radial * std::cos(u), radial * std::sin(u), r * std::sin(v), true);
    }
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> jitter(-0.25, 0.25);
  const int m = static_cast<int>(std::ceil(big + r));
  for (int i = -m; i <= m; ++i)
    for (int j = -m; j <= m; ++j)
      for (int k = -m; k <= m; ++k) {
        const double x = i + jitter(rng), y = j + jitter(rng), z = k + jitter(rng);
        const double tube = std::hypot(std::hypot(x, y) - big, z);
        if (tube < r - 0.5) s.add(x, y, z, false);
      }
  return s;
}

// Unit lattice box [0, nx-1] x [0, ny-1] x [0, nz-1], the particles on its faces flagged.
inline Solid lattice_box(int nx, int ny, int nz) {
  Solid s;
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x)
        s.add(x, y, z, x == 0 || y == 0 || z == 0 || x == nx - 1 || y == ny - 1 || z == nz - 1);
  return s;
}

// The distance from p to the surface of the box [0, a] x [0, b] x [0, c] (inside or out).
inline double box_distance(const double* p, const std::array<double, 3>& size) {
  double outside = 0.0, inside = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    const double d = std::max(-p[k], p[k] - size[k]);
    if (d > 0.0) outside += d * d;
    inside = std::min(inside, -d);
  }
  return outside > 0.0 ? std::sqrt(outside) : inside;
}

// The solid cylinder of radius r around the z axis, 0 <= z <= h: boundary particles in rings of
// spacing about 1 on the side (a ring on each rim) and on the caps (rings of radius r - 1, r - 2, ...,
// and the centre), the interior a unit lattice jittered by +-0.25 at least half a spacing inside.
inline Solid sampled_cylinder(double r, double h) {
  Solid s;
  const int around = static_cast<int>(std::round(2.0 * M_PI * r));
  for (int z = 0; z <= static_cast<int>(h); ++z)
    for (int i = 0; i < around; ++i) {
      const double a = 2.0 * M_PI * (i + 0.5 * (z % 2)) / around;
      s.add(r * std::cos(a), r * std::sin(a), z, true);
    }
  for (const double z : {0.0, h}) {
    s.add(0.0, 0.0, z, true);
    for (double q = r - 1.0; q > 0.5; q -= 1.0) {
      const int n = static_cast<int>(std::round(2.0 * M_PI * q));
      for (int i = 0; i < n; ++i) {
        const double a = 2.0 * M_PI * (i + 0.5) / n;
        s.add(q * std::cos(a), q * std::sin(a), z, true);
      }
    }
  }
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> jitter(-0.25, 0.25);
  const int m = static_cast<int>(std::ceil(r));
  for (int i = -m; i <= m; ++i)
    for (int j = -m; j <= m; ++j)
      for (int k = 0; k <= static_cast<int>(h); ++k) {
        const double x = i + jitter(rng), y = j + jitter(rng), z = k + jitter(rng);
        if (std::hypot(x, y) < r - 0.5 && z > 0.5 && z < h - 0.5) s.add(x, y, z, false);
      }
  return s;
}

// The solid's surface as reconstruct_surface makes it from the boundary flags and their normals
// (boundary_normals at the options' rho).
inline SurfaceMesh solid_surface(const Solid& s, const SurfaceOptions& options,
                                 SurfaceStats* stats = nullptr) {
  const std::vector<double> n = boundary_normals(s.coordinates, 3, s.is_boundary, {.rho = options.rho});
  return reconstruct_surface(s.coordinates, 3, s.is_boundary, n, options, stats);
}

}  // namespace brink::test
