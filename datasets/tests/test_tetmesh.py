"""gmsh volumes: the particles are exactly the tetrahedra's vertices, fill the surface's volume,
and their count can be steered to a requested size. Skipped when gmsh is missing."""

import numpy as np
import pytest

import mesh_volume
from brinkdata import surfaces, tetmesh
from brinkdata.particle_io import read_particles, read_sidecar
from shapes import icosphere

pytestmark = pytest.mark.skipif(not tetmesh.gmsh_available(),
                                reason="gmsh Python module missing (apt-get install python3-gmsh)")


def signed_tet_volumes(nodes, tets):
    a, b, c, d = (nodes[tets[:, k]] for k in range(4))
    return np.einsum("ij,ij->i", b - a, np.cross(c - a, d - a)) / 6.0


@pytest.mark.parametrize("remesh", [False, True])
def test_particles_are_the_tetrahedra_vertices(remesh):
    v, t = icosphere(3)
    size = surfaces.mean_edge_length(v, t)
    nodes, tets, tris = tetmesh.tetrahedralize(v, t, size, remesh=remesh)
    # Every particle is a vertex of some tetrahedron, and every tetrahedron vertex a particle.
    assert np.array_equal(np.unique(tets), np.arange(len(nodes)))
    # The tetrahedra tile the faceted ball: no inverted elements, total volume = enclosed volume.
    vol = np.abs(signed_tet_volumes(nodes, tets))
    assert vol.min() > 0
    assert np.isclose(vol.sum(), surfaces.enclosed_volume(nodes, tris), rtol=1e-9)
    assert abs(vol.sum() / surfaces.enclosed_volume(v, t) - 1) < 0.02
    assert np.linalg.norm(nodes, axis=1).max() <= 1.0 + 1e-6
    if not remesh:
        # The paper's recipe keeps the input surface: its vertices are all among the particles.
        assert len(tris) == len(t)
        assert np.isclose(surfaces.mean_edge_length(nodes, tris), size)


def test_same_mesh_every_run():
    v, t = icosphere(3)
    runs = [tetmesh.tetrahedralize(v, t, 0.2, remesh=True)[0] for _ in range(2)]
    assert np.array_equal(runs[0], runs[1])


def test_cli_writes_tet_vertices_with_rho_the_tet_edge(tmp_path):
    v, t = icosphere(3)
    surfaces.write_stl(tmp_path / "ball.stl", v, t)
    assert mesh_volume.main([str(tmp_path / "ball.stl"), "--out-dir", str(tmp_path)]) == 0
    points = read_particles(tmp_path / "ball_volume.ply")
    meta = read_sidecar(tmp_path / "ball_volume.ply")
    assert meta["count"] == len(points) > len(v)  # surface vertices plus interior ones
    # The paper's recipe: element size = the input surface's mean edge; the surface is kept.
    assert np.isclose(meta["surface_mean_edge"], surfaces.mean_edge_length(v, t), rtol=1e-6)
    assert np.isclose(meta["element_size"], meta["surface_mean_edge"], rtol=1e-6)
    # rho is the mean (unique) edge of the tetrahedra, which gmsh makes longer than the surface's.
    nodes, tets, _ = tetmesh.tetrahedralize(*surfaces.read_surface(str(tmp_path / "ball.stl")),
                                            meta["element_size"], remesh=False)
    assert np.array_equal(nodes, points)
    assert meta["rho"] == meta["tet_mean_edge"] == tetmesh.mean_tet_edge_length(nodes, tets)
    assert meta["rho_from"] == "tet_mean_edge"
    assert meta["rho"] > meta["surface_mean_edge"]
    header = open(tmp_path / "ball_volume.ply", "rb").read(1000).split(b"end_header")[0]
    assert b"comment rho %.17g" % meta["rho"] in header
    assert b"comment surface_mean_edge %.17g" % meta["surface_mean_edge"] in header


def test_cli_rho_from_surface(tmp_path):
    v, t = icosphere(3)
    surfaces.write_stl(tmp_path / "ball.stl", v, t)
    assert mesh_volume.main([str(tmp_path / "ball.stl"), "--rho-from", "surface",
                             "--out-dir", str(tmp_path)]) == 0
    meta = read_sidecar(tmp_path / "ball_volume.ply")
    assert meta["rho"] == meta["surface_mean_edge"]
    assert np.isclose(meta["rho"], surfaces.mean_edge_length(v, t), rtol=1e-6)  # float32 STL


def test_target_count_is_met(tmp_path):
    v, t = icosphere(3)
    surfaces.write_stl(tmp_path / "ball.stl", v, t)
    assert mesh_volume.main([str(tmp_path / "ball.stl"), "--target-count", "4000",
                             "--out-dir", str(tmp_path)]) == 0
    meta = read_sidecar(tmp_path / "ball_volume.ply")
    assert abs(meta["count"] / 4000 - 1) <= 0.02
    assert meta["remesh"] is True


def test_cli_subdivide_writes_its_reference(tmp_path):
    from shapes import OCTAHEDRON_TRIANGLES, OCTAHEDRON_VERTICES
    surfaces.write_stl(tmp_path / "octahedron.stl", OCTAHEDRON_VERTICES, OCTAHEDRON_TRIANGLES)
    assert mesh_volume.main([str(tmp_path / "octahedron.stl"), "--subdivide", "2", "--size", "0.2",
                             "--remesh", "--out-dir", str(tmp_path)]) == 0
    meta = read_sidecar(tmp_path / "octahedron_volume.ply")
    assert meta["subdivide"] == 2 and "Loop-subdivided 2 times" in meta["source"]
    # The reference written is the subdivided surface (its points to the bit), closed, outward.
    rv, rt = surfaces.read_surface(str(tmp_path / "octahedron_volume_surface.obj"))
    sv, st = surfaces.loop_subdivide(*surfaces.read_surface(str(tmp_path / "octahedron.stl")), 2)
    assert np.array_equal(np.unique(rv, axis=0), np.unique(sv, axis=0)) and len(rt) == len(st)
    assert surfaces.is_closed_manifold(rt)
    assert np.isclose(surfaces.enclosed_volume(rv, rt), abs(surfaces.enclosed_volume(sv, st)))
    points = read_particles(tmp_path / "octahedron_volume.ply")
    assert np.abs(points).sum(axis=1).max() < 1.0  # inside the octahedron, which the surface rounds
    assert len(points) == meta["count"]


def test_cli_refuses_negative_subdivide(tmp_path):
    surfaces.write_stl(tmp_path / "ball.stl", *icosphere(2))
    with pytest.raises(SystemExit) as e:
        mesh_volume.main([str(tmp_path / "ball.stl"), "--subdivide", "-1", "--out-dir", str(tmp_path)])
    assert e.value.code == 2
