"""The reader matrix (docs/readers.md, scripts/reader_matrix.py): VTK, meshio and Open3D still read
every output the page marks ✓, with every array in its type and values; the page's table is its
JSON; and the checker itself sees a wrong type, a missing array and a changed value."""
import importlib.util
import json
import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest

from conftest import SOURCE_DIR

SCRIPT = SOURCE_DIR / "scripts" / "reader_matrix.py"
READERS = ("vtk", "meshio", "open3d")  # ParaView's column runs in its own CI stage


def matrix_module():
    spec = importlib.util.spec_from_file_location("reader_matrix", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def fresh(cli, tmp_path_factory):
    for module in ("vtkmodules", "meshio", "open3d"):
        pytest.importorskip(module)
    work = tmp_path_factory.mktemp("reader_matrix")
    env = {**os.environ, "BRINK_CLI": cli, "OMP_WAIT_POLICY": "PASSIVE", "OMP_NUM_THREADS": "2"}
    result = subprocess.run([sys.executable, str(SCRIPT), "--reader", *READERS, "--work", str(work)],
                            capture_output=True, text=True, encoding="utf-8", env=env)
    assert result.returncode == 0, result.stderr
    rows = [json.loads(line) for line in result.stdout.splitlines()]
    return {(row["reader"], row["format"]): row for row in rows}


def test_every_cell_the_docs_mark_read_still_reads(fresh):
    documented = json.loads((SOURCE_DIR / "docs" / "reader_matrix.json").read_text(encoding="utf-8"))
    promised = [row for row in documented if row["reader"] in READERS and row["status"] == "✓"]
    assert len(promised) >= 18, "docs/reader_matrix.json promises fewer cells than it did (18)"
    broken = matrix_module().broken_cells(list(fresh.values()))
    assert not broken, "docs/readers.md says ✓, but:\n" + "\n".join(broken)
    # The legacy .vtk outputs are the ones meshio, VTK and ParaView all read (issue 24): pinned here.
    for form in ("particles .vtk", "mesh .vtk", "curves .vtk", matrix_module().SECTIONS):
        for reader in ("vtk", "meshio"):
            assert fresh[(reader, form)]["status"] == "✓", (reader, form, fresh[(reader, form)]["why"])


def test_docs_table_is_the_json():
    result = subprocess.run([sys.executable, str(SCRIPT), "--docs", "--check"], capture_output=True, text=True,
                            encoding="utf-8")
    assert result.returncode == 0, result.stdout + result.stderr


def test_the_checker_sees_a_wrong_type_a_missing_array_and_a_changed_value():
    m = matrix_module()
    n = 6
    points = np.arange(3 * n, dtype=float).reshape(n, 3)
    row = {"kind": "particles", "file": "x.vtu",
           "expected": {"positions": points, "boundary": np.array([215, 0, 1, 1, 0, 1], np.uint8),
                        "nx": np.linspace(0, 1, n), "velocity": np.ones((n, 3), np.float32)}}
    exact = m.Read(points, {"boundary": row["expected"]["boundary"].copy(), "Normals": np.column_stack(
        [np.linspace(0, 1, n)] * 3), "velocity_0": np.ones(n, np.float32), "velocity_1": np.ones(n, np.float32),
                                "velocity_2": np.ones(n, np.float32)})
    assert m.summarise(m.check(row, exact)) == ("✓", "")  # PLY-style names are found
    signed = m.Read(points, {**exact.arrays, "boundary": row["expected"]["boundary"].view(np.int8)})
    status, why = m.summarise(m.check(row, signed))
    assert status == "✗" and "boundary read as int8 (brink wrote uint8)" in why
    lost = m.Read(points, {k: v for k, v in exact.arrays.items() if not k.startswith("velocity")})
    assert m.summarise(m.check(row, lost)) == ("✗", "no velocity")
    moved = m.Read(points + 1e-9, exact.arrays)
    assert m.summarise(m.check(row, moved))[0] == "✗"
    narrowed = m.Read(points, {**exact.arrays, "Normals": exact.arrays["Normals"].astype(np.float32)})
    assert "nx read as float32 (brink wrote float64), values rounded to it" in m.summarise(m.check(row, narrowed))[1]
