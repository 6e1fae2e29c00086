"""Points on a triangle mesh and their distances to another, for checks of a stated distance bound
(decimation): the mesh's vertices plus random points spread by area, and Open3D's exact point-triangle
distance (its raycasting scene, float32, so relative to the mesh's first vertex to keep the digits)."""
import os

os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")

import numpy as np  # noqa: E402
import open3d as o3d  # noqa: E402


def surface_samples(vertices, triangles, count, seed):
    """The vertices, then COUNT points uniform by area over the triangles."""
    vertices = np.asarray(vertices, dtype=np.float64)
    corners = vertices[np.asarray(triangles)]
    area = np.linalg.norm(np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0]), axis=1)
    rng = np.random.default_rng(seed)
    t = rng.choice(len(corners), count, p=area / area.sum())
    a, b = rng.random(count), rng.random(count)
    flip = a + b > 1  # fold the unit square onto the triangle
    a[flip], b[flip] = 1 - a[flip], 1 - b[flip]
    c = corners[t]
    return np.concatenate([vertices, c[:, 0] + a[:, None] * (c[:, 1] - c[:, 0]) + b[:, None] * (c[:, 2] - c[:, 0])])


def distances_to(vertices, triangles, points):
    """Each point's distance to the mesh (VERTICES, TRIANGLES)."""
    vertices = np.asarray(vertices, dtype=np.float64)
    origin = vertices[0]
    scene = o3d.t.geometry.RaycastingScene()
    scene.add_triangles(o3d.core.Tensor((vertices - origin).astype(np.float32)),
                        o3d.core.Tensor(np.asarray(triangles, dtype=np.uint32)))
    points = np.asarray(points, dtype=np.float64) - origin
    return scene.compute_distance(o3d.core.Tensor(points.astype(np.float32))).numpy()
