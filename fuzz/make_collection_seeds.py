"""Writes the seeds of fuzz/corpus/collection for the collection harness (collection_fuzzer.cpp): an
index, then the files it names, joined by the harness's separator. The .pvtu indexes and their pieces
are VTK's own (vtkXMLPUnstructuredGridWriter), renamed to the harness's p0.vtu ... names; the .pvd
indexes are ParaView's layout.  Run: /usr/bin/python3 fuzz/make_collection_seeds.py"""
import pathlib
import re
import tempfile

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkUnstructuredGrid
from vtkmodules.vtkIOParallelXML import vtkXMLPUnstructuredGridWriter

SEPARATOR = b"\n--brink-file--\n"
out = pathlib.Path(__file__).resolve().parent / "corpus" / "collection"
out.mkdir(parents=True, exist_ok=True)
rng = np.random.default_rng(1)


def grid(n):
    data = vtkUnstructuredGrid()
    points = vtkPoints()
    points.SetData(numpy_to_vtk(rng.random((n, 3))))
    data.SetPoints(points)
    rho = numpy_to_vtk(rng.random(n))
    rho.SetName("rho")
    data.GetPointData().AddArray(rho)
    return data


def pvtu(pieces, mode):
    """A VTK-written .pvtu over `pieces` pieces and their bytes, its Sources renamed p0.vtu ..."""
    with tempfile.TemporaryDirectory() as tmp:
        writer = vtkXMLPUnstructuredGridWriter()
        writer.SetFileName(f"{tmp}/q.pvtu")
        writer.SetNumberOfPieces(pieces)
        writer.SetStartPiece(0)
        writer.SetEndPiece(pieces - 1)
        writer.SetInputData(grid(4 * pieces))
        writer.SetDataModeToAscii() if mode == "ascii" else writer.SetDataModeToBinary()
        writer.Write()
        index = pathlib.Path(f"{tmp}/q.pvtu").read_text()
        sources = re.findall(r'Source="([^"]+)"', index)
        members = [pathlib.Path(tmp, s).read_bytes() for s in sources]
        for i, s in enumerate(sources):
            index = index.replace(f'Source="{s}"', f'Source="p{i}.vtu"')
        return index.encode(), members


def pvd(files, times=True):
    lines = ['<?xml version="1.0"?>', '<VTKFile type="Collection" version="0.1">', "  <Collection>"]
    for i, f in enumerate(files):
        step = f' timestep="{0.5 * i}"' if times else ""
        lines.append(f'    <DataSet{step} group="" part="0" file="{f}"/>')
    lines += ["  </Collection>", "</VTKFile>", ""]
    return "\n".join(lines).encode()


def seed(name, index, members):
    (out / name).write_bytes(SEPARATOR.join([index] + members))


for mode in ("ascii", "binary"):
    index, members = pvtu(2, mode)
    seed(f"pvtu_2_{mode}", index, members)
index, members = pvtu(3, "ascii")
seed("pvtu_3_ascii", index, members)
_, members = pvtu(2, "ascii")
seed("pvd_frames", pvd(["p0.vtu", "p1.vtu"]), members)
seed("pvd_untimed", pvd(["p0.vtu", "p1.vtu"], times=False), members)
seed("pvd_of_the_pvtu", pvd(["index.pvtu", "p0.vtu"]), [pvtu(2, "ascii")[1][0]])
seed("pvd_in_folder", pvd(["./p0.vtu", "sub/../p1.vtu"]), members)
