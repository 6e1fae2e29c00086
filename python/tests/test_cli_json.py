"""`brink detect/reconstruct --json`: every stdout line is a JSON object (Python's json parses it), its
figures agree with the outputs written and with brink.read, and a failing frame gives an error object
with the exit code of a run without --json."""
import json
import os
import shutil

import numpy as np
import pytest

import brink
from conftest import FRAMES, run_cli


def json_lines(stdout):
    return [json.loads(line) for line in stdout.splitlines()]


def test_detect_json_per_frame_and_total(cli, tmp_path):
    path, rho = FRAMES["dam_break_2d"]
    # Two frames, one with a quote and a backslash in its name: the file names must be escaped.
    odd = tmp_path / 'dam "b"\\2.xyz'
    shutil.copy(path, odd)
    code, out, err = run_cli(cli, "detect", path, odd, "--output-dir", tmp_path / "o", "--output-format", "txt",
                             "--rho", repr(rho), "--json")
    assert code == 0, err
    objects = json_lines(out)
    assert [o["kind"] for o in objects] == ["frame", "frame", "total"]
    for o, source in zip(objects, [path, odd]):
        flags = np.loadtxt(o["output"], dtype=np.uint8)
        assert o["file"] == str(source)
        assert o["particles"] == len(brink.read(source).points) == len(flags)
        assert o["boundary"] == int(flags.sum())
        assert o["rho"] == rho and o["method"] == "hpr"
        assert set(o["stages"]) == {"grid", "viewpoints", "visibility"}
        assert o["seconds"] >= 0 and o["viewpoints"] >= o["cavity_viewpoints"] >= 0
    total = objects[-1]
    assert total["frames"] == 2 and total["failed"] == 0
    assert total["particles"] == sum(o["particles"] for o in objects[:2])
    assert total["boundary"] == sum(o["boundary"] for o in objects[:2])


@pytest.mark.parametrize("keep_going", [True, False])
def test_failing_frame_gives_error_object_and_todays_exit_code(cli, tmp_path, keep_going):
    path, rho = FRAMES["dam_break_2d"]
    bad = tmp_path / "bad.xyz"
    bad.write_text("not a number\n")
    args = ["detect", bad, path, "--output-dir", tmp_path / "o", "--rho", repr(rho)]
    if keep_going:
        args.append("--keep-going")
    code, out, err = run_cli(cli, *args, "--json")
    plain_code, _, plain_err = run_cli(cli, *args)
    assert code == plain_code == 1
    objects = json_lines(out)
    assert objects[0]["kind"] == "error" and objects[0]["file"] == str(bad)
    assert str(bad) in objects[0]["error"] and objects[0]["error"] in plain_err
    if keep_going:
        assert [o["kind"] for o in objects] == ["error", "frame", "total"]
        assert objects[-1]["failed"] == 1 and objects[-1]["frames"] == 1
    else:
        assert len(objects) == 1  # the batch stops at the first bad frame, as without --json


def test_reconstruct_json_mesh_and_curves(cli, tmp_path):
    path, rho = FRAMES["bunny_3d"]
    mesh_path = tmp_path / "bunny.obj"
    code, out, err = run_cli(cli, "reconstruct", path, "-o", mesh_path, "--rho", repr(rho), "--json",
                             "--check-mesh", "--threads", 2)
    assert code == 0, err
    frame, total = json_lines(out)
    mesh = frame["mesh"]
    check = brink.inspect_mesh(*_obj_mesh(mesh_path))  # the mesh as written, inspected again
    for key in ("triangles", "vertices", "components", "closed", "manifold", "zero_area_triangles"):
        assert mesh[key] == check[key], key
    assert mesh["self_intersecting_pairs"] == check["self_intersecting_pairs"] == 0
    assert mesh["volume"] == pytest.approx(check["volume"], rel=1e-6)
    assert set(frame["stages"]) == {"detect", "normals", "apss", "cleanup"}
    assert total["kind"] == "total" and total["boundary"] == frame["boundary"]

    path2d, rho2d = FRAMES["dam_break_2d"]
    code, out, err = run_cli(cli, "reconstruct", path2d, "-o", tmp_path / "dam.svg", "--rho", repr(rho2d),
                             "--json")
    assert code == 0, err
    frame, _ = json_lines(out)
    curves = brink.reconstruct_curves(brink.read(path2d).points, rho2d, threads=2)
    assert frame["curves"]["count"] == len(curves.curves)
    assert frame["curves"]["area"] == pytest.approx(curves.area, rel=1e-9)


def _obj_mesh(path):
    """Vertices and triangles of an OBJ file (v and f lines, 1-based indices)."""
    vertices, triangles = [], []
    for line in path.read_text().splitlines():
        parts = line.split()
        if parts and parts[0] == "v":
            vertices.append([float(v) for v in parts[1:4]])
        elif parts and parts[0] == "f":
            triangles.append([int(p.split("/")[0]) - 1 for p in parts[1:4]])
    return np.array(vertices), np.array(triangles, dtype=np.int64)


def test_python_results_are_json_ready_with_the_clis_keys(cli, tmp_path):
    path, rho = FRAMES["bunny_3d"]
    points = brink.read(path).points
    result = brink.find_boundary(points, rho, threads=2)
    summary = json.loads(json.dumps(result.as_dict()))  # survives a JSON round trip unchanged
    assert summary == result.as_dict()
    code, out, err = run_cli(cli, "detect", path, "-o", tmp_path / "f.txt", "--rho", repr(rho), "--json")
    assert code == 0, err
    frame = json_lines(out)[0]
    for key in ("method", "particles", "boundary", "viewpoints", "cavity_viewpoints"):
        assert summary[key] == frame[key], key
    assert set(summary["stages"]) == set(frame["stages"])
    scores = brink.compare(points, rho, methods=["hpr", "exact"], threads=2)
    json.dumps([s.as_dict() for s in scores])
    json.dumps(brink.evaluate(result.is_boundary, brink.exact_boundary(points, rho)).as_dict())


def test_file_names_that_are_not_utf8_still_give_valid_json(cli, tmp_path):
    path, rho = FRAMES["dam_break_2d"]
    odd = tmp_path / os.fsdecode(b"dam_\xff_\xc3\xa9.xyz")  # one stray byte, one UTF-8 e-acute
    shutil.copy(path, odd)
    code, out, err = run_cli(cli, "detect", odd, "-o", tmp_path / "f.txt", "--rho", repr(rho), "--json")
    assert code == 0, err
    frame = json_lines(out)[0]
    assert frame["file"].endswith("dam_\ufffd_\u00e9.xyz")
