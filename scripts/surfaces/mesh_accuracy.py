#!/usr/bin/python3
"""Distances between a mesh and a reference mesh, both ways, in units of rho: mean / p95 / max over
200,000 random points of each (by area, Open3D's sampler) to the other (Open3D's raycasting scene),
and the enclosed volume against the reference's. The figures of "The fits' normals" in
docs/surfaces.md.

    /usr/bin/python3 scripts/surfaces/mesh_accuracy.py MESH REFERENCE RHO
"""

import os
import sys

os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")
import numpy as np  # noqa: E402
import open3d as o3d  # noqa: E402

o3d.utility.set_verbosity_level(o3d.utility.VerbosityLevel.Error)


def load(path):
    m = o3d.io.read_triangle_mesh(path)
    if len(m.triangles) == 0:
        sys.exit(f"{os.path.basename(sys.argv[0])}: {path}: no triangles read")
    return m, np.asarray(m.vertices), np.asarray(m.triangles)


def scene(vertices, triangles):
    s = o3d.t.geometry.RaycastingScene()
    s.add_triangles(o3d.core.Tensor(vertices.astype(np.float32)), o3d.core.Tensor(triangles.astype(np.uint32)))
    return s


def volume(vertices, triangles):
    v = vertices[triangles]
    return np.einsum("ij,ij->i", v[:, 0], np.cross(v[:, 1], v[:, 2])).sum() / 6.0


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    mesh, V, T = load(sys.argv[1])
    ref, RV, RT = load(sys.argv[2])
    rho = float(sys.argv[3])
    samples = 200000
    a = scene(RV, RT).compute_distance(
        o3d.core.Tensor(np.asarray(mesh.sample_points_uniformly(samples).points).astype(np.float32))).numpy() / rho
    b = scene(V, T).compute_distance(
        o3d.core.Tensor(np.asarray(ref.sample_points_uniformly(samples).points).astype(np.float32))).numpy() / rho
    print("%s: mesh->ref %.4f / %.4f / %.3f, ref->mesh %.4f / %.4f / %.3f, volume %+.3f%%" % (
        os.path.basename(sys.argv[1]), a.mean(), np.percentile(a, 95), a.max(), b.mean(), np.percentile(b, 95),
        b.max(), 100.0 * (volume(V, T) / volume(RV, RT) - 1.0)))


if __name__ == "__main__":
    main()
