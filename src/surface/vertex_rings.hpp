// Each vertex's triangles in one array (CSR, by counting sort in the triangles' order), and for each
// entry the triangle's corner before that vertex, from which the neighbour across an edge follows: the
// pull's feet and guards (particle_pull.cpp), the rims' refinement (rim_refinement.cpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "brink/surface.hpp"

namespace brink::surface {

struct VertexRings {
  // Vertex v's triangles are ring[first[v]] .. ring[first[v + 1] - 1]; before[r] is the corner of
  // ring[r] that comes before v.
  std::vector<std::uint32_t> first, ring, before;

  explicit VertexRings(const SurfaceMesh& mesh) {
    const std::size_t nv = mesh.vertex_count();
    first.assign(nv + 1, 0);
    for (const std::uint32_t v : mesh.triangles) ++first[v + 1];
    for (std::size_t v = 0; v < nv; ++v) first[v + 1] += first[v];
    ring.resize(mesh.triangles.size());
    before.resize(mesh.triangles.size());
    std::vector<std::uint32_t> at(first.begin(), first.end() - 1);
    for (std::uint32_t t = 0; t < mesh.triangle_count(); ++t)
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t r = at[mesh.triangles[3 * std::size_t(t) + k]]++;
        ring[r] = t, before[r] = mesh.triangles[3 * std::size_t(t) + (k + 2) % 3];
      }
  }

  // The triangle across edge e (corners e, e + 1) of t on an oriented mesh: the one round corner e
  // where corner e + 1 comes before it; t itself on an open edge.
  std::uint32_t across(const SurfaceMesh& mesh, std::uint32_t t, int e) const {
    const std::uint32_t a = mesh.triangles[3 * std::size_t(t) + e];
    const std::uint32_t b = mesh.triangles[3 * std::size_t(t) + (e + 1) % 3];
    for (std::uint32_t r = first[a]; r < first[a + 1]; ++r)
      if (before[r] == b) return ring[r];
    return t;
  }
};

}  // namespace brink::surface
