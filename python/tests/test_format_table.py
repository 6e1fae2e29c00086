"""brink.formats() is what the readers and writers do: every extension it lists for a writer writes,
in any case, and reads back where it lists a reader; the rest are refused by name; docs/formats.md is
its table."""
import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest

import brink

SOURCE = pathlib.Path(os.environ.get("BRINK_SOURCE_DIR", pathlib.Path(__file__).parents[2]))


def test_every_particle_writer_extension_writes_in_any_case_and_reads_back_where_listed(tmp_path):
    points = np.random.default_rng(2).random((30, 3))
    flags = np.arange(30) % 2 == 0
    for row in brink.formats():
        if not row["particles_as"]:
            continue
        path = tmp_path / ("Frame" + row["extension"].upper())
        brink.write(path, points, labels={"boundary": flags})
        if row["particles_as"] == "text":  # labels alone, one per line: no particle file to read back
            np.testing.assert_array_equal(np.loadtxt(path), flags, err_msg=row["extension"])
            continue
        if row["reads_as"]:
            got, attributes = brink.read(path)
            np.testing.assert_allclose(got, points, rtol=1e-6 if row["extension"].startswith(".bgeo") else 0,
                                       err_msg=row["extension"])
            # .xyz has no header: the label comes back as the 4th column.
            label = attributes["column_4" if row["particles_as"] == "xyz" else "boundary"]
            np.testing.assert_array_equal(label, flags, err_msg=row["extension"])


def test_extensions_without_a_writer_or_reader_are_refused_by_name(tmp_path):
    points = np.random.default_rng(2).random((10, 3))
    for row in brink.formats():
        path = tmp_path / ("f" + row["extension"])
        if not row["particles_as"]:
            with pytest.raises(brink.InputError, match="unknown output extension"):
                brink.write(path, points)
        if not row["reads_as"]:
            path.write_text("0 0 0\n")
            with pytest.raises(brink.InputError, match=r"unknown file extension|collection"):
                brink.read(path)


def test_docs_table_is_the_library_table():
    script = SOURCE / "scripts" / "format_table.py"
    result = subprocess.run([sys.executable, str(script), "--check", str(SOURCE / "docs" / "formats.md")],
                            capture_output=True, text=True, env={**os.environ})
    assert result.returncode == 0, result.stdout + result.stderr
