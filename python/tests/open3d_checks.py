"""Open3D's own mesh checks, with its self-intersection test run on pieces of the mesh.

TriangleMesh.get_self_intersecting_triangles() compares every pair of triangles (quadratic: a minute for
87K triangles), skipping pairs that share a vertex. Two triangles whose boxes overlap both overlap some
cube of a grid over the mesh, so running the same call on the triangles overlapping each cube (in the
mesh's own indices) finds the same pairs with Open3D's own predicate, in seconds."""
import os

os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")

import numpy as np  # noqa: E402
import open3d as o3d  # noqa: E402

o3d.utility.set_verbosity_level(o3d.utility.VerbosityLevel.Error)


def legacy_mesh(vertices, triangles):
    return o3d.geometry.TriangleMesh(o3d.utility.Vector3dVector(np.asarray(vertices, dtype=np.float64)),
                                     o3d.utility.Vector3iVector(np.asarray(triangles, dtype=np.int32)))


def self_intersecting_pairs(vertices, triangles, per_piece=1500):
    """The pairs (i, j), i < j, that Open3D's get_self_intersecting_triangles() reports, as a set."""
    vertices, triangles = np.asarray(vertices, dtype=np.float64), np.asarray(triangles, dtype=np.int64)
    if len(triangles) == 0:
        return set()
    corners = vertices[triangles]
    lo, hi = corners.min(axis=1), corners.max(axis=1)
    span = hi.max(axis=0) - lo.min(axis=0)
    cubes = max(1, int(np.ceil((len(triangles) / per_piece) ** (1 / 3))))
    side = span.max() / cubes * (1 + 1e-9) + 1e-300
    origin = lo.min(axis=0)
    first = np.floor((lo - origin) / side).astype(np.int64)
    last = np.floor((hi - origin) / side).astype(np.int64)
    members = {}
    for t in range(len(triangles)):
        for x in range(first[t, 0], last[t, 0] + 1):
            for y in range(first[t, 1], last[t, 1] + 1):
                for z in range(first[t, 2], last[t, 2] + 1):
                    members.setdefault((x, y, z), []).append(t)
    pairs = set()
    for ids in members.values():
        ids = np.asarray(ids)
        piece = legacy_mesh(vertices, triangles[ids])
        for i, j in np.asarray(piece.get_self_intersecting_triangles()):
            a, b = int(ids[i]), int(ids[j])
            pairs.add((min(a, b), max(a, b)))
    return pairs


def open3d_verdict(vertices, triangles):
    """Open3D's is_edge_manifold(allow_boundary_edges=False), is_vertex_manifold(), its self-intersecting
    pairs, and is_watertight() (the three together, as TriangleMesh::IsWatertight defines it)."""
    mesh = legacy_mesh(vertices, triangles)
    edge, vertex = mesh.is_edge_manifold(False), mesh.is_vertex_manifold()
    pairs = self_intersecting_pairs(vertices, triangles)
    return {"edge_manifold": edge, "vertex_manifold": vertex, "self_intersecting_pairs": len(pairs),
            "watertight": edge and vertex and not pairs}
