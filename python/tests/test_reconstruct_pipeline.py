"""brink.reconstruct is what `brink reconstruct` runs: one library call whose named options come from
one table, so the CLI's flags, Python's keywords and their help cannot drift apart."""
import inspect
import subprocess

import pytest

import brink
from conftest import run_cli

# (frame, CLI flags, the same as keywords, output extension)
CASES = [
    ("bunny_3d", [], {}, "ply"),
    ("bunny_3d", ["--surface", "imls", "--cell-size", "0.4", "--normals"],
     {"surface": "imls", "cell_size": 0.4, "vertex_normals": True}, "vtp"),
    ("bunny_3d", ["--surface-kernel", "0.6", "--band", "1.5", "--min-component", "0", "--smooth", "2"],
     {"kernel": 0.6, "band": 1.5, "min_component": 0, "smooth": 2}, "ply"),
    ("bunny_3d", ["--surface", "colorfield", "--normals"], {"surface": "colorfield", "vertex_normals": True}, "ply"),
    ("dam_break_2d", [], {}, "vtk"),
    ("dam_break_2d", ["--curve-field", "imls", "--curve-kernel", "1.5", "--offset", "0"],
     {"curve_field": "imls", "kernel": 1.5, "offset": 0.0}, "vtp"),
]


@pytest.mark.parametrize("name,flags,keywords,extension", CASES)
def test_python_writes_the_cli_bytes(cli, frames, tmp_path, name, flags, keywords, extension):
    path, points, rho = frames[name]
    by_cli = tmp_path / f"cli.{extension}"
    code, _, err = run_cli(cli, "reconstruct", path, "-o", by_cli, "--rho", repr(rho), "-q", *flags)
    assert code == 0, err
    result = brink.reconstruct(points, rho, **keywords)
    by_python = tmp_path / f"python.{extension}"
    if result["mesh"] is not None:
        brink.write_mesh(by_python, result["mesh"])
    else:
        brink.write_curves(by_python, result["curves"])
    assert by_python.read_bytes() == by_cli.read_bytes()


def test_the_wrappers_are_the_pipeline(frames):
    _, bunny, rho = frames["bunny_3d"]
    whole = brink.reconstruct(bunny, rho, surface="imls")
    mesh = brink.reconstruct_surface(bunny, rho, surface="imls")
    assert (mesh.vertices == whole["mesh"].vertices).all()
    assert [name for name, _ in whole["stages"]] == ["detect", "normals", "imls", "cleanup"]
    assert whole["boundary_count"] == int(whole["is_boundary"].sum())
    given = brink.reconstruct(bunny, rho, is_boundary=whole["is_boundary"], normals=whole["normals"],
                              surface="imls")
    assert given["is_boundary"] is None and [n for n, _ in given["stages"]] == ["imls", "cleanup"]
    assert (given["mesh"].triangles == mesh.triangles).all()
    # reconstruct returns every boundary particle's normal; reconstruct_surface, which returns the mesh
    # alone, lets the surface compute them only where its planes need them: the same mesh.
    assert whole["normals"].shape == bunny.shape and whole["mesh"].stats["colour_field_normals"] == 0
    assert 0 < mesh.stats["colour_field_normals"] < whole["boundary_count"] // 10
    assert (mesh.triangles == whole["mesh"].triangles).all()


def test_every_option_is_a_flag_and_a_documented_keyword(cli):
    done = subprocess.run([cli, "reconstruct", "--help"], capture_output=True, encoding="utf-8")
    assert done.returncode == 0
    help_text = done.stdout
    doc = " ".join(inspect.getdoc(brink.reconstruct).split())
    for row in brink.reconstruct_parameters():
        if row["name"] != "threads":
            assert row["flag"] + " " in help_text or row["flag"] + "," in help_text, row["flag"]
        assert f"{row['name']} (" in doc or row["name"] == "threads", row["name"]
        if row["kind"] != "flag" and row["name"] != "threads":
            assert row["default"] in doc, row["name"]


def test_options_that_do_not_apply_are_refused(frames):
    _, disk, rho = frames["dam_break_2d"]
    _, bunny, bunny_rho = frames["bunny_3d"]
    with pytest.raises(brink.InputError, match="depth is for 3D meshes"):
        brink.reconstruct(disk, rho, depth=6)
    with pytest.raises(brink.InputError, match="band is for the apss and imls surfaces, not poisson"):
        brink.reconstruct(bunny, bunny_rho, surface="poisson", band=2.0)
    with pytest.raises(brink.InputError, match="unknown option 'cel_size'"):
        brink.reconstruct(bunny, bunny_rho, cel_size=0.5)
    with pytest.raises(brink.InputError, match="reconstruct_surface: 3D points only"):
        brink.reconstruct_surface(disk, rho)
    # None is "not given": the default.
    assert len(brink.reconstruct(disk, rho, kernel=None, offset=None)["curves"]) == 1
