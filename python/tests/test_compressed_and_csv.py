"""brink.read of gzip-compressed files (every NAME.EXT.gz of brink.formats()) equals the plain file's;
a truncated stream raises brink.InputError naming the file. CSV output: VTK's vtkDelimitedTextReader
(what ParaView's CSV reader is) reads its header and every column, and brink.read reads it back."""
import gzip
import os

import numpy as np
import pytest

import brink
from conftest import FRAMES


def gz_extensions():
    return [f["extension"] + ".gz" for f in brink.formats() if f["gzip"]]


def test_formats_list_the_gzip_column():
    extensions = gz_extensions()
    assert {".xyz.gz", ".csv.gz", ".ply.gz", ".vtk.gz", ".vtu.gz", ".vtp.gz"} <= set(extensions)
    assert ".h5.gz" not in extensions and ".npz.gz" not in extensions


@pytest.mark.parametrize("extension", [".ply", ".vtk", ".vtu", ".vtp", ".xyz", ".csv"])
def test_gzip_file_reads_as_the_plain_one(tmp_path, extension):
    path, rho = FRAMES["bunny_3d"]
    points, _ = brink.read(path)
    flags = brink.detect(points, rho, threads=2)
    plain = tmp_path / f"bunny{extension}"
    brink.write(plain, points, labels={"boundary": flags})
    packed = tmp_path / f"bunny{extension}.gz"
    packed.write_bytes(gzip.compress(plain.read_bytes()))
    a, b = brink.read(plain), brink.read(packed)
    np.testing.assert_array_equal(a.points, b.points)
    assert a.attributes.keys() == b.attributes.keys()
    for name in a.attributes:
        np.testing.assert_array_equal(a.attributes[name], b.attributes[name])
    cut = tmp_path / f"cut{extension}.gz"
    cut.write_bytes(packed.read_bytes()[: len(packed.read_bytes()) // 2])
    with pytest.raises(brink.InputError, match=f"cut{extension}.gz.*(truncated|ends early)"):
        brink.read(cut)


def test_csv_output_reads_in_vtk_and_back_in_brink(tmp_path):
    vtk = pytest.importorskip("vtk")
    path, rho = FRAMES["bunny_3d"]
    points, _ = brink.read(path)
    flags = brink.detect(points, rho, threads=2)
    normals = brink.boundary_normals(points, flags, rho, threads=2)
    out = tmp_path / "bunny.csv"
    brink.write(out, points, labels={"boundary": flags}, attributes={"Normals": normals})
    reader = vtk.vtkDelimitedTextReader()  # ParaView's CSV reader
    reader.SetFileName(str(out))
    reader.SetHaveHeaders(True)
    reader.SetDetectNumericColumns(True)
    reader.SetFieldDelimiterCharacters(",")
    reader.Update()
    table = reader.GetOutput()
    names = [table.GetColumnName(c) for c in range(table.GetNumberOfColumns())]
    assert names == ["x", "y", "z", "Normals:0", "Normals:1", "Normals:2", "boundary"]
    assert table.GetNumberOfRows() == len(points)
    from vtk.util.numpy_support import vtk_to_numpy
    column = {n: vtk_to_numpy(table.GetColumnByName(n)) for n in names}
    np.testing.assert_array_equal(np.column_stack([column["x"], column["y"], column["z"]]), points)
    np.testing.assert_array_equal(column["boundary"].astype(bool), flags)
    np.testing.assert_array_equal(np.column_stack([column[f"Normals:{k}"] for k in range(3)]), normals)
    # Table To Points on x, y, z, as a ParaView user would: the points VTK makes are brink's.
    to_points = vtk.vtkTableToPolyData()
    to_points.SetInputConnection(reader.GetOutputPort())
    to_points.SetXColumn("x")
    to_points.SetYColumn("y")
    to_points.SetZColumn("z")
    to_points.Update()
    assert to_points.GetOutput().GetNumberOfPoints() == len(points)
    again = brink.read(out)
    np.testing.assert_array_equal(again.points, points)
    np.testing.assert_array_equal(again.attributes["boundary"].astype(bool), flags)
