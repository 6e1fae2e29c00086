#!/usr/bin/python3
"""Reads curve files with VTK's own readers (python3-vtk9) and prints, per file, one line:
`points curves closed holes areas`, where closed counts the curves whose segments run round a loop
back to their first point and areas lists each curve's 'area' value. A .vtp holds one polyline per
curve (its last point id its first), a legacy .vtk one LINE cell per segment with the cell array
'curve' naming its curve. Exit 3 when vtk cannot be imported (the test skips then)."""
import sys

try:
    import vtk
except ImportError:
    sys.exit(3)


def read(path):
    reader = vtk.vtkXMLPolyDataReader() if path.endswith(".vtp") else vtk.vtkUnstructuredGridReader()
    reader.SetFileName(path)
    if hasattr(reader, "ReadAllFieldsOn"):
        reader.ReadAllScalarsOn()
        reader.ReadAllFieldsOn()
    reader.Update()
    if reader.GetErrorCode() != 0:
        raise SystemExit("vtk could not read " + path)
    return reader.GetOutput()


def cells(data):
    """Each cell's point ids."""
    ids = vtk.vtkIdList()
    out = []
    for c in range(data.GetNumberOfCells()):
        data.GetCellPoints(c, ids)
        out.append([ids.GetId(i) for i in range(ids.GetNumberOfIds())])
    return out


def values(data, name):
    array = data.GetCellData().GetArray(name)
    return [array.GetValue(i) for i in range(array.GetNumberOfTuples())]


def curves_of(data):
    """(closed, hole, area) per curve."""
    area, hole = values(data, "area"), values(data, "hole")
    if data.IsA("vtkPolyData"):
        return [(len(ids) > 3 and ids[0] == ids[-1], int(h), a) for ids, h, a in zip(cells(data), hole, area)]
    segments = cells(data)
    assert all(data.GetCellType(c) == vtk.VTK_LINE for c in range(len(segments)))
    curve = values(data, "curve")
    out = []
    for k in sorted(set(curve)):
        mine = [s for s, c in zip(segments, curve) if c == k]
        chained = all(mine[i][1] == mine[(i + 1) % len(mine)][0] for i in range(len(mine)))
        first = curve.index(k)
        out.append((len(mine) >= 3 and chained, int(hole[first]), area[first]))
    return out


for path in sys.argv[1:]:
    data = read(path)
    found = curves_of(data)
    print(data.GetNumberOfPoints(), len(found), sum(c for c, _, _ in found), sum(h for _, h, _ in found),
          " ".join(repr(a) for _, _, a in found))
