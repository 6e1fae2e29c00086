#!/usr/bin/python3
"""Reads curve files with VTK's own readers (python3-vtk9) and prints, per file, one line:
`points lines closed areas` where closed counts the lines whose last point id is their first and
areas lists the 'area' cell values. Exit 3 when vtk cannot be imported (the test skips then)."""
import sys

try:
    import vtk
except ImportError:
    sys.exit(3)


def read(path):
    reader = vtk.vtkXMLPolyDataReader() if path.endswith(".vtp") else vtk.vtkPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    if reader.GetErrorCode() != 0:
        raise SystemExit("vtk could not read " + path)
    return reader.GetOutput()


for path in sys.argv[1:]:
    data = read(path)
    lines = data.GetLines()
    ids = vtk.vtkIdList()
    lines.InitTraversal()
    closed = 0
    while lines.GetNextCell(ids):
        closed += ids.GetNumberOfIds() > 3 and ids.GetId(0) == ids.GetId(ids.GetNumberOfIds() - 1)
    area = data.GetCellData().GetArray("area")
    hole = data.GetCellData().GetArray("hole")
    areas = [area.GetValue(i) for i in range(area.GetNumberOfTuples())]
    holes = [int(hole.GetValue(i)) for i in range(hole.GetNumberOfTuples())]
    print(data.GetNumberOfPoints(), data.GetNumberOfLines(), closed, sum(holes),
          " ".join(repr(a) for a in areas))
