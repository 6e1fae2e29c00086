"""Reads a .pvtu as ParaView does (VTK's vtkXMLPUnstructuredGridReader) and each of its pieces with
meshio, and prints the 'boundary' labels in input order (by 'input_index') from both, one line each,
for the MPI tests to compare with the serial run."""
import sys
import xml.etree.ElementTree as ElementTree
from pathlib import Path

import meshio
import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLPUnstructuredGridReader


def in_order(index, labels):
    out = np.full(len(index), 255, dtype=np.int64)
    out[index] = labels
    return "".join(str(v) for v in out)


index_path = Path(sys.argv[1])
reader = vtkXMLPUnstructuredGridReader()
reader.SetFileName(str(index_path))
reader.Update()
grid = reader.GetOutput()
points = grid.GetPointData()
print("vtk", in_order(vtk_to_numpy(points.GetArray("input_index")), vtk_to_numpy(points.GetArray("boundary"))))

index, labels = [], []
for piece in ElementTree.parse(index_path).getroot().iter("Piece"):
    mesh = meshio.read(index_path.parent / piece.get("Source"))
    index.append(mesh.point_data["input_index"])
    labels.append(mesh.point_data["boundary"])
print("meshio", in_order(np.concatenate(index), np.concatenate(labels)))
