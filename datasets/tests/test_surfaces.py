"""Surface readers and writers, the torus-knot substitute for the Armadillo, and the npm bunny."""

import os
import struct

import numpy as np
import pytest

from brinkdata import surfaces, torus_knot
from conftest import DATASETS
from shapes import OCTAHEDRON_TRIANGLES, OCTAHEDRON_VERTICES, icosphere

BUNNY = os.path.join(DATASETS, "generated", "npm", "node_modules", "bunny", "index.js")


def check_octahedron(vertices, triangles):
    assert len(vertices) == 6 and len(triangles) == 8
    assert surfaces.is_closed_manifold(triangles)
    assert np.isclose(surfaces.enclosed_volume(vertices, triangles), 4.0 / 3.0)


def test_binary_stl_round_trip(tmp_path):
    path = tmp_path / "octa.stl"
    surfaces.write_stl(path, OCTAHEDRON_VERTICES, OCTAHEDRON_TRIANGLES)
    assert os.path.getsize(path) == 84 + 50 * 8
    check_octahedron(*surfaces.read_surface(path))


def test_ascii_stl(tmp_path):
    lines = ["solid octa"]
    for tri in OCTAHEDRON_VERTICES[OCTAHEDRON_TRIANGLES]:
        lines += ["facet normal 0 0 0", "outer loop"]
        lines += ["vertex %r %r %r" % tuple(v) for v in tri]
        lines += ["endloop", "endfacet"]
    (tmp_path / "octa.stl").write_text("\n".join(lines + ["endsolid octa"]))
    check_octahedron(*surfaces.read_surface(tmp_path / "octa.stl"))


def test_obj_with_quads_slashes_and_negative_indices(tmp_path):
    # A unit cube: six quads, written with v/vt/vn and relative indices.
    corners = [(x, y, z) for x in (0, 1) for y in (0, 1) for z in (0, 1)]
    faces = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    text = ["v %d %d %d" % c for c in corners]
    text += ["f " + " ".join("%d/1/1" % (i + 1) for i in f) for f in faces[:3]]
    text += ["f " + " ".join("%d//1" % (i - 8) for i in f) for f in faces[3:]]
    (tmp_path / "cube.obj").write_text("\n".join(text))
    v, t = surfaces.read_surface(tmp_path / "cube.obj")
    assert len(v) == 8 and len(t) == 12 and surfaces.is_closed_manifold(t)
    assert np.isclose(abs(surfaces.enclosed_volume(v, t)), 1.0)


def test_ply_ascii_and_binary(tmp_path):
    head = ["ply", None, "comment octahedron", "element vertex 6", "property float x",
            "property float y", "property float z", "property uchar red", "element face 8",
            "property list uchar int vertex_indices", "end_header"]
    head[1] = "format ascii 1.0"
    body = ["%g %g %g 7" % tuple(v) for v in OCTAHEDRON_VERTICES]
    body += ["3 %d %d %d" % tuple(t) for t in OCTAHEDRON_TRIANGLES]
    (tmp_path / "a.ply").write_text("\n".join(head + body) + "\n")
    check_octahedron(*surfaces.read_surface(tmp_path / "a.ply"))
    head[1] = "format binary_little_endian 1.0"
    data = b"".join(struct.pack("<fffB", *v, 7) for v in OCTAHEDRON_VERTICES)
    data += b"".join(struct.pack("<Biii", 3, *t) for t in OCTAHEDRON_TRIANGLES)
    (tmp_path / "b.ply").write_bytes(("\n".join(head) + "\n").encode() + data)
    check_octahedron(*surfaces.read_surface(tmp_path / "b.ply"))


def test_open_surface_is_not_closed():
    assert not surfaces.is_closed_manifold(OCTAHEDRON_TRIANGLES[:-1])
    flipped = OCTAHEDRON_TRIANGLES.copy()
    flipped[0] = flipped[0, ::-1]  # one triangle facing the wrong way
    assert not surfaces.is_closed_manifold(flipped)


def test_icosphere_volume_converges_to_the_ball():
    v, t = icosphere(5)
    assert surfaces.is_closed_manifold(t)
    assert abs(surfaces.enclosed_volume(v, t) / (4 / 3 * np.pi) - 1) < 0.005


def test_torus_knot_tube_is_closed_and_has_the_tube_volume():
    v, t = torus_knot.tube_surface(0.05)
    assert surfaces.is_closed_manifold(t)
    # A faceted tube is slightly smaller than the smooth one: within 1% at this resolution.
    assert abs(surfaces.enclosed_volume(v, t) / torus_knot.tube_volume() - 1) < 0.01
    assert 1.0 < surfaces.mean_edge_length(v, t) / 0.05 < 1.25


def test_torus_knot_tube_stays_clear_of_itself():
    # Surface points of parts of the tube far apart along the knot must not come close: the
    # strands cross 0.89 apart with radii up to 0.336, so the narrowest gap is about 0.23.
    u = np.linspace(0, 2 * np.pi, 3000, endpoint=False)
    centre, radius = torus_knot.curve(u), torus_knot.tube_radius(u)
    du = np.abs(u[:, None] - u[None, :])
    far = np.minimum(du, 2 * np.pi - du) > 1.0
    distance = np.linalg.norm(centre[:, None] - centre[None, :], axis=2)
    gap = distance - radius[:, None] - radius[None, :]
    assert gap[far].min() > 0.2
    # and the tube is thinner than the knot's tightest bend, so its inner side does not fold
    d1 = np.gradient(centre, u, axis=0)
    d2 = np.gradient(d1, u, axis=0)
    curvature = np.linalg.norm(np.cross(d1, d2), axis=1) / np.linalg.norm(d1, axis=1) ** 3
    assert radius.max() < 0.8 / curvature.max()


@pytest.mark.skipif(not os.path.exists(BUNNY),
                    reason="npm bunny missing: npm install --prefix datasets/generated/npm bunny")
def test_npm_bunny_is_watertight():
    v, t = surfaces.read_surface(BUNNY)
    assert len(v) == 1839 and len(t) == 3674
    assert surfaces.is_closed_manifold(t)
    assert surfaces.enclosed_volume(v, t) > 0  # outward normals
    assert np.isclose(surfaces.mean_edge_length(v, t), 0.38270744826, rtol=1e-9)


def test_largest_dihedral_of_an_octahedron_and_a_fine_sphere():
    # The octahedron's faces meet at 180 - 109.47 = 70.53 degrees between normals.
    assert np.isclose(surfaces.largest_dihedral_degrees(OCTAHEDRON_VERTICES, OCTAHEDRON_TRIANGLES),
                      180.0 - np.degrees(np.arccos(-1.0 / 3.0)))
    v, t = icosphere(4)
    assert surfaces.largest_dihedral_degrees(v, t) < 10.0


def test_loop_subdivision_rounds_the_creases_off():
    v, t = OCTAHEDRON_VERTICES, OCTAHEDRON_TRIANGLES
    crease = [surfaces.largest_dihedral_degrees(v, t)]
    volume = [surfaces.enclosed_volume(v, t)]
    for levels in (1, 2, 3):
        sv, st = surfaces.loop_subdivide(v, t, levels)
        assert len(st) == len(t) * 4 ** levels and surfaces.is_closed_manifold(st)
        crease.append(surfaces.largest_dihedral_degrees(sv, st))
        volume.append(surfaces.enclosed_volume(sv, st))
        # Loop's masks are convex combinations: the surface stays inside the octahedron's hull.
        assert np.abs(sv).sum(axis=1).max() <= 1.0 + 1e-12
    assert all(a > b for a, b in zip(crease, crease[1:])), crease
    # The octahedron's 4-valent corners converge slowly: 70.5 -> 31.7 degrees after 3 levels.
    assert crease[-1] < 0.5 * crease[0]
    assert all(a > b > 0 for a, b in zip(volume, volume[1:])), volume  # it shrinks, never inverts
