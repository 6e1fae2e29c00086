#!/usr/bin/env python3
"""The reader matrix: every output format brink writes, read back by another tool.

    PYTHONPATH=build/python scripts/reader_matrix.py --reader vtk meshio open3d   # JSON rows on stdout
    xvfb-run pvpython scripts/reader_matrix.py --reader paraview                  # ParaView's own readers
    scripts/reader_matrix.py --docs ROWS.jsonl ...    # merge rows into docs/reader_matrix.json, write
    scripts/reader_matrix.py --docs --check           #   docs/readers.md; --check: exit 1 if stale
    ... --reader paraview --check-docs                # exit 1 if a cell the docs mark ✓ is not (CI)

It writes, on the bundled frames (data/), the particle outputs of `brink detect` (the bunny with an
input attribute of every numeric type, a float32 vector, the boundary flags and --normals where the
format holds them; a legacy .vtk input with every section kind), the meshes of `brink reconstruct`
(--normals, --interpolate-attributes) and the 2D curves of the vortex frame. Each file is then read
by the chosen reader, and every array brink wrote must be there with its type (kind, signedness and
width) and its values. The reference is brink itself: the library's results (detect,
boundary_normals, reconstruct_surface, reconstruct_curves) and brink's own reader for the types each
format stores. One JSON row per format and reader: status "✓" (every array), "✗" (why: what is
missing or different) or "—" (the reader has no reader for the format).

Under pvpython, where the brink module may not import, the files are written by BRINK_PYTHON
(default /usr/bin/python3) running this script with --write-only. BRINK_CLI names the CLI (default
build/bin/brink)."""
import argparse
import json
import os
import pathlib
import subprocess
import sys
import tempfile

os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")  # Open3D's OpenMP busy-waits on a shared machine
os.environ.setdefault("OMP_NUM_THREADS", "2")

import numpy as np  # noqa: E402

SOURCE = pathlib.Path(__file__).resolve().parent.parent
DATA = SOURCE / "data"
BUNNY, BUNNY_RHO = DATA / "bunny_volume_14k.ply", 0.30269443325815193
VORTEX, VORTEX_RHO = DATA / "sandim_vortex_frame100.dat", 0.022105
DOCS_JSON, DOCS_MD = SOURCE / "docs" / "reader_matrix.json", SOURCE / "docs" / "readers.md"
BEGIN, END = "<!-- reader-matrix begin -->", "<!-- reader-matrix end -->"
READERS = ["vtk", "meshio", "open3d", "paraview"]
NUMERIC = ["int8", "uint8", "int16", "uint16", "int32", "uint32", "int64", "uint64", "float32", "float64"]
PARTICLES = ["txt", "xyz", "csv", "ply", "vtk", "vtu", "vtp", "bgeo", "bgeo.gz"]
NORMALS = {"ply", "vtk", "vtu", "vtp"}  # detect --normals writes there
MESHES = ["ply", "vtk", "vtp", "obj", "stl"]
CURVES = ["vtk", "vtp", "svg"]
SECTIONS = "particles .vtk (legacy input with NORMALS, TENSORS, COLOR_SCALARS, TEXTURE_COORDINATES, FIELD)"
NOT_YET = {}  # formats brink writes that the matrix does not read yet: row -> why


class Unsupported(Exception):
    """The reader has no reader for this format."""


class Misread(Exception):
    """The reader takes the extension for another format."""


def extension(path):
    """brink's extension of a file: the name after its first dot (.bgeo.gz, .vtk)."""
    return "." + pathlib.Path(path).name.split(".", 1)[1]


# ---------------------------------------------------------------------------------------------------
# Writing: brink's outputs and what each must hold.

def cli():
    path = os.environ.get("BRINK_CLI") or str(SOURCE / "build" / "bin" / "brink")
    if not os.access(path, os.X_OK):
        sys.exit(f"reader_matrix: no brink CLI at {path} (set BRINK_CLI)")
    return path


def run(*args):
    result = subprocess.run([cli(), *map(str, args), "-q"], capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit(f"reader_matrix: brink {' '.join(map(str, args))}: {result.stderr.strip()}")


def input_attributes(n):
    """An attribute of every numeric type, with values past the signed range of each unsigned one
    (a reader that reads uint8 as int8 turns 215 into -41), and a float32 vector."""
    i = np.arange(n)
    out = {}
    for t in NUMERIC:
        dtype = np.dtype(t)
        if dtype.kind == "f":
            out[t] = (i * 0.37 - 11.5).astype(t)
        else:
            info = np.iinfo(dtype)
            step = dtype.type(max(1, info.max // n))
            at = i.astype(dtype)
            out[t] = info.max - at * step if dtype.kind == "u" else info.min + at * step
    out["velocity"] = np.random.default_rng(7).uniform(-2, 2, (n, 3)).astype(np.float32)
    return out


def legacy_with_every_section(path, points):
    """An ASCII legacy VTK file whose point data has every section kind brink reads."""
    n = len(points)
    rng = np.random.default_rng(3)
    sections = {
        "SCALARS rho double 1\nLOOKUP_TABLE default": 1000 + rng.random(n),
        "VECTORS vel float": rng.uniform(-1, 1, (n, 3)).astype(np.float32),
        "NORMALS nrm float": rng.uniform(-1, 1, (n, 3)).astype(np.float32),
        "TENSORS stress double": rng.uniform(-1, 1, (n, 9)),
        "COLOR_SCALARS colour 3": rng.integers(0, 256, (n, 3)) / 255.0,
        "TEXTURE_COORDINATES uv 2 float": rng.random((n, 2)).astype(np.float32),
        "FIELD FieldData 1\ntags 2 %d unsigned_char" % n: rng.integers(0, 256, (n, 2)),
    }
    with open(path, "w") as f:
        f.write("# vtk DataFile Version 3.0\nevery section\nASCII\nDATASET POLYDATA\n")
        f.write(f"POINTS {n} double\n")
        np.savetxt(f, points, fmt="%.17g")
        f.write(f"VERTICES {n} {2 * n}\n")
        np.savetxt(f, np.column_stack([np.ones(n, int), np.arange(n)]), fmt="%d")
        f.write(f"POINT_DATA {n}\n")
        for head, values in sections.items():
            f.write(head + "\n")
            np.savetxt(f, values.reshape(n, -1), fmt="%d" if values.dtype.kind in "iu" else "%.9g")


def as_written(path, *, dim=3):
    """What brink's own reader finds in one of its outputs: positions and arrays in the types the
    format stores (PLY: int64 as float64, BGEO: 32-bit), as the reference of the other readers."""
    import brink
    points, attributes = brink.read(path, dim=dim)
    return points, {name: np.asarray(values) for name, values in attributes.items()}


def write_all(work):
    """Writes every output into `work` and returns the manifest: per row its file, kind and the
    expected arrays (saved in work/expected.npz)."""
    import brink
    work = pathlib.Path(work)
    expected = {}
    rows = []

    def add(row, kind, path, arrays, **extra):
        for name, values in arrays.items():
            expected[f"{row}|{name}"] = values
        rows.append({"row": row, "kind": kind, "file": str(path), "arrays": list(arrays), **extra})

    # Particles: the bunny with every attribute type, as a .vtu input.
    points, _ = brink.read(BUNNY)
    n = len(points)
    attributes = input_attributes(n)
    source = work / "input.vtu"
    brink.write(source, points, attributes=attributes)
    flags = brink.detect(points, BUNNY_RHO)
    normals = brink.boundary_normals(points, flags, BUNNY_RHO)
    for ext in PARTICLES:
        out = work / f"particles.{ext}"
        run("detect", source, "-o", out, "--rho", BUNNY_RHO, *(["--normals"] if ext in NORMALS else []))
        if ext == "txt":  # the labels alone, one per line
            add(f"particles .{ext}", "labels", out, {"boundary": flags.astype(np.uint8)})
            continue
        got_points, stored = as_written(out)
        if ext == "xyz":  # x y z label, no header
            arrays = {"positions": got_points, "boundary": stored["column_4"]}
        else:
            arrays = {"positions": got_points, **stored}
        # brink's reader must agree with the library before it is anyone's reference.
        tolerance = 1e-6 if ext.startswith("bgeo") else 0
        np.testing.assert_allclose(got_points, points, rtol=tolerance, err_msg=ext)
        np.testing.assert_array_equal(arrays["boundary"].astype(bool), flags, err_msg=ext)
        if ext in NORMALS:
            got = np.column_stack([stored[c] for c in ("nx", "ny", "nz")]) if ext == "ply" else stored["Normals"]
            np.testing.assert_array_equal(got, normals, err_msg=ext)
        add(f"particles .{ext}", "particles", out, arrays)

    # A legacy input with every section: the .vtk output keeps them as arrays meshio reads too.
    legacy = work / "sections_input.vtk"
    legacy_with_every_section(legacy, points)
    out = work / "sections.vtk"
    run("detect", legacy, "-o", out, "--rho", BUNNY_RHO)
    got_points, stored = as_written(out)
    add(SECTIONS, "particles", out, {"positions": got_points, **stored})

    # Meshes: normals and two interpolated attributes where the format holds them.
    interpolate = {"velocity": attributes["velocity"], "float64": attributes["float64"]}
    mesh = brink.reconstruct_surface(points, BUNNY_RHO, vertex_normals=True, interpolate_attributes=interpolate,
                                     threads=2)
    for ext in MESHES:
        out = work / f"surface.{ext}"
        options = {"stl": [], "obj": ["--normals"]}.get(ext, ["--normals", "--interpolate-attributes",
                                                               "velocity,float64"])
        run("reconstruct", source, "-o", out, "--rho", BUNNY_RHO, "--threads", 2, *options)
        # STL stores float32 corners; the others brink's doubles.
        arrays = {"positions": mesh.vertices.astype(np.float32 if ext == "stl" else np.float64),
                  "triangles": mesh.triangles.astype(np.int64)}
        if ext != "stl":
            arrays["Normals"] = mesh.normals
        if ext not in ("stl", "obj"):
            arrays.update(mesh.attributes)
        add(f"mesh .{ext}", "mesh", out, arrays)

    # Curves of the 2D vortex frame (4 curves, 2 holes).
    xy, _ = brink.read(VORTEX)
    curves = brink.reconstruct_curves(xy, VORTEX_RHO)
    sizes = [len(c) for c in curves.curves]
    stacked = np.column_stack([np.vstack(curves.curves), np.zeros(sum(sizes))])
    for ext in CURVES:
        out = work / f"curves.{ext}"
        run("reconstruct", VORTEX, "-o", out, "--rho", VORTEX_RHO)
        if ext == "svg":
            add(f"curves .{ext}", "drawing", out, {})
            continue
        areas, holes = np.asarray(curves.areas), np.asarray(curves.holes).astype(np.uint8)
        if ext == "vtk":  # one LINE cell per segment, cell data of its curve
            owner = np.repeat(np.arange(len(sizes)), sizes)
            arrays = {"area": areas[owner], "hole": holes[owner], "curve": owner.astype(np.int32)}
        else:
            arrays = {"area": areas, "hole": holes}
        add(f"curves .{ext}", "curves", out, {"positions": stacked, **arrays}, sizes=sizes)
    np.savez(work / "expected.npz", **expected)
    (work / "manifest.json").write_text(json.dumps(rows))
    return rows


def load_written(work):
    rows = json.loads((pathlib.Path(work) / "manifest.json").read_text())
    with np.load(pathlib.Path(work) / "expected.npz") as stored:
        expected = {key: stored[key] for key in stored.files}
    for row in rows:
        row["expected"] = {name: expected[f"{row['row']}|{name}"] for name in row["arrays"]}
    return rows


# ---------------------------------------------------------------------------------------------------
# Reading: each reader gives positions, point arrays and, for meshes and curves, cells.

class Read:
    def __init__(self, points, arrays, cells=None, cell_arrays=None, note=""):
        self.points = np.asarray(points)
        self.arrays = arrays
        self.cells = cells  # list of point-id arrays
        self.cell_arrays = cell_arrays or {}
        self.note = note


def from_vtk_data(data):
    """Points, point data, cells and cell data of a VTK data set (VTK's readers and ParaView's)."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    if data.IsA("vtkTable"):
        columns = {data.GetColumnName(i): vtk_to_numpy(data.GetColumn(i)) for i in range(data.GetNumberOfColumns())}
        return Read(np.zeros((0, 3)), columns)
    if data.IsA("vtkMultiBlockDataSet"):
        if data.GetNumberOfBlocks() != 1:
            raise ValueError(f"{data.GetNumberOfBlocks()} blocks")
        data = data.GetBlock(0)
    if data is None or data.GetPoints() is None:
        raise ValueError("no points")

    def arrays(attributes):
        out = {}
        for i in range(attributes.GetNumberOfArrays()):
            array = attributes.GetArray(i)
            if array is not None:
                out[array.GetName()] = vtk_to_numpy(array)
        return out

    from vtkmodules.vtkCommonCore import vtkIdList
    ids = vtkIdList()
    cells = []
    for c in range(data.GetNumberOfCells()):
        data.GetCellPoints(c, ids)
        cells.append(np.array([ids.GetId(k) for k in range(ids.GetNumberOfIds())]))
    return Read(vtk_to_numpy(data.GetPoints().GetData()), arrays(data.GetPointData()), cells,
                arrays(data.GetCellData()))


def table_as_points(columns, note):
    """A CSV's columns as points (x, y, z) and arrays. CSV holds text, so a reader's column type
    (integers where every value is one) says nothing of brink's: every column is compared as float64."""
    numeric = {name: np.asarray(values, np.float64) for name, values in columns.items()
               if np.asarray(values).dtype.kind in "iuf"}
    if not all(c in numeric for c in "xyz"):
        raise ValueError(f"no x, y, z columns (got {', '.join(columns)})")
    points = np.column_stack([numeric.pop(c) for c in "xyz"])
    return Read(points, numeric, note=note)


def read_vtk(row):
    import vtkmodules.vtkIOGeometry as geometry
    import vtkmodules.vtkIOLegacy as legacy
    import vtkmodules.vtkIOPLY as ply
    import vtkmodules.vtkIOXML as xml
    path = row["file"]
    ext = extension(path)
    if ext == ".csv":  # ParaView's CSV reader is this one
        import vtkmodules.vtkIOInfovis as infovis
        reader = infovis.vtkDelimitedTextReader()
        reader.SetFileName(path)
        reader.SetHaveHeaders(True)
        reader.SetDetectNumericColumns(True)
        reader.SetFieldDelimiterCharacters(",")
        reader.Update()
        return table_as_points(from_vtk_data(reader.GetOutput()).arrays, "vtkDelimitedTextReader, columns as numbers")
    if ext == ".vtk":
        reader = legacy.vtkUnstructuredGridReader()
        reader.ReadAllScalarsOn(), reader.ReadAllVectorsOn(), reader.ReadAllNormalsOn()
        reader.ReadAllTensorsOn(), reader.ReadAllFieldsOn(), reader.ReadAllColorScalarsOn()
        reader.ReadAllTCoordsOn()
    else:
        makers = {".ply": ply.vtkPLYReader, ".vtu": xml.vtkXMLUnstructuredGridReader,
                  ".vtp": xml.vtkXMLPolyDataReader, ".obj": geometry.vtkOBJReader, ".stl": geometry.vtkSTLReader}
        if ext not in makers:
            raise Unsupported(f"VTK has no {ext} reader")
        reader = makers[ext]()
    reader.SetFileName(path)
    reader.Update()
    return from_vtk_data(reader.GetOutput())


def read_meshio(row):
    import meshio
    from meshio._helpers import reader_map, _filetypes_from_path
    path = pathlib.Path(row["file"])
    try:
        types = _filetypes_from_path(path)
    except (ValueError, KeyError, meshio.ReadError):
        types = []
    if not any(t in reader_map for t in types):
        raise Unsupported(f"meshio has no {extension(path)} reader")
    mesh = meshio.read(path)
    cells = [cell for block in mesh.cells for cell in block.data]
    cell_arrays = {name: np.concatenate([np.asarray(b).reshape(len(b), -1) for b in blocks])
                   for name, blocks in mesh.cell_data.items()}
    return Read(mesh.points, dict(mesh.point_data), cells, cell_arrays)


def read_open3d(row):
    import open3d as o3d
    o3d.utility.set_verbosity_level(o3d.utility.VerbosityLevel.Error)
    path = row["file"]
    ext = extension(path)
    if row["kind"] == "mesh":
        if ext not in (".ply", ".obj", ".stl"):
            raise Unsupported(f"Open3D reads no {ext} mesh")
        mesh = o3d.io.read_triangle_mesh(path)
        arrays = {"Normals": np.asarray(mesh.vertex_normals)} if mesh.has_vertex_normals() else {}
        return Read(np.asarray(mesh.vertices), arrays, list(np.asarray(mesh.triangles)),
                    note="Open3D keeps positions, normals and colours only")
    if row["kind"] != "particles" or ext not in (".ply", ".xyz"):
        raise Unsupported(f"Open3D reads no {ext} {row['kind']}")
    cloud = o3d.io.read_point_cloud(path)
    arrays = {"Normals": np.asarray(cloud.normals)} if cloud.has_normals() else {}
    return Read(np.asarray(cloud.points), arrays, note="Open3D keeps positions, normals and colours only")


def read_paraview(row):
    from paraview import servermanager, simple
    path = row["file"]
    ext = extension(path)
    # ParaView's readers for the extension, from its list of file types, before any is asked about
    # the file: its PLOT3D reader's test crashes pvpython (SIGSEGV) on brink's text .xyz.
    factory = servermanager.vtkSMProxyManager.GetProxyManager().GetReaderFactory()
    if factory.GetNumberOfRegisteredPrototypes() == 0:
        factory.UpdateAvailableReaders()
    types = factory.GetSupportedFileTypes(servermanager.ActiveConnection.Session).split(";;")
    offered = [t.split(" (")[0] for t in types
               if not t.startswith("Supported Types") and f"*{ext} " in t.replace(")", " ")]
    if not offered:
        raise Unsupported(f"ParaView has no {ext} reader")
    if any("PLOT3D" in name for name in offered):
        raise Misread(f"ParaView offers {' and '.join(offered)} for {ext}, not a table; its PLOT3D reader "
                      "crashes pvpython on the file")
    reader = simple.OpenDataFile(path)
    for prop in ("ReadAllScalars", "ReadAllVectors", "ReadAllNormals", "ReadAllTensors", "ReadAllFields",
                 "ReadAllColorScalars", "ReadAllTCoords"):
        if reader.GetProperty(prop) is not None:
            reader.GetProperty(prop).SetData(1)
    reader.UpdatePipeline()
    got = from_vtk_data(servermanager.Fetch(reader))
    if ext == ".csv":  # a table; Table To Points makes it points, with x, y, z as here
        got = table_as_points(got.arrays, "")
    got.note = f"opened with ParaView's {reader.GetXMLName()}"
    simple.Delete(reader)
    return got


READ = {"vtk": read_vtk, "meshio": read_meshio, "open3d": read_open3d, "paraview": read_paraview}


def reader_version(reader):
    try:
        if reader == "vtk":
            from vtkmodules.vtkCommonCore import vtkVersion
            return "VTK " + vtkVersion.GetVTKVersion()
        if reader == "meshio":
            import meshio
            return "meshio " + meshio.__version__
        if reader == "open3d":
            import open3d
            return "Open3D " + open3d.__version__
        from paraview import servermanager
        return "ParaView " + servermanager.vtkSMProxyManager.GetParaViewSourceVersion().split()[-1]
    except Exception as e:  # noqa: BLE001 - reported in the row
        return f"{reader} (version unknown: {e})"


# ---------------------------------------------------------------------------------------------------
# Checking one file's reading against what brink wrote.

def kind_name(dtype):
    return np.dtype(dtype).name


def lookup(arrays, name, columns):
    """The reader's array for brink's `name`: by name; a PLY's nx/ny/nz as a reader's Normals column;
    a k-component array as the k properties name_0 ... name_{k-1} of a PLY."""
    if name in arrays:
        return np.asarray(arrays[name])
    if name in ("nx", "ny", "nz") and "Normals" in arrays:
        return np.asarray(arrays["Normals"])[:, "xyz".index(name[1])]
    if name == "Normals" and all(c in arrays for c in ("nx", "ny", "nz")):  # a mesh's PLY properties
        return np.column_stack([np.asarray(arrays[c]).ravel() for c in ("nx", "ny", "nz")])
    if name == "Normals" and "obj:vn" in arrays:  # meshio's name for an OBJ's vn lines
        return np.asarray(arrays["obj:vn"])
    parts = [f"{name}_{k}" for k in range(columns)]
    if columns > 1 and all(p in arrays for p in parts):
        return np.column_stack([np.asarray(arrays[p]).ravel() for p in parts])
    return None


def differ(got, want):
    """'values differ' and by how much, relative to the largest value."""
    got, want = np.asarray(got, np.float64), np.asarray(want, np.float64)
    scale = max(np.abs(want).max(initial=0.0), 1e-300)
    return f"values differ (by up to {np.abs(got - want).max(initial=0.0) / scale:.1g} of the largest)"


def compare(name, want, got, where=None):
    """'' when `got` is `want` in type and values; else what differs. `where` picks rows (corners)."""
    if got is None:
        return "missing"
    got = np.asarray(got)
    want = np.asarray(want)
    if got.size != want.size and where is None:
        return f"{got.size} values for {want.size}"
    got = got.reshape(len(got), -1) if got.ndim else got.reshape(1, 1)
    want = want.reshape(len(want), -1) if want.ndim else want.reshape(1, 1)
    if where is not None:
        got, want = got[where[1]], want[where[0]]
    problems = []
    if np.dtype(got.dtype).newbyteorder("=") != np.dtype(want.dtype).newbyteorder("="):
        problems.append(f"read as {kind_name(got.dtype)} (brink wrote {kind_name(want.dtype)})")
    same = np.array_equal(got.astype(np.float64), want.astype(np.float64)) if got.shape == want.shape else False
    if not same and got.shape == want.shape and np.dtype(got.dtype).itemsize < np.dtype(want.dtype).itemsize:
        same = np.array_equal(got, want.astype(got.dtype))  # the reader's narrower type: rounded alike?
        if same:
            problems.append("values rounded to it")
    elif not same and got.shape == want.shape and want.dtype == np.float64 and np.array_equal(
            got.astype(np.float32), want.astype(np.float32)):
        same = True
        problems.append("values rounded to float32")
    if not same:
        problems.append(differ(got, want) if got.shape == want.shape else f"shape {got.shape} for {want.shape}")
    return ", ".join(problems)


def check_positions(want, got):
    """'' when the reader's points are brink's, exactly or rounded to float32 (VTK's PLY, OBJ and STL
    readers and tinyobjloader keep float32 points by design: not counted against them)."""
    got, want = np.asarray(got), np.asarray(want)
    if got.shape != want.shape:
        return f"{len(got)} points for {len(want)}"
    if np.array_equal(got.astype(np.float64), want.astype(np.float64)):
        return ""
    if np.array_equal(got.astype(np.float32), want.astype(np.float32)):
        return ""
    return differ(got, want)


def check(row, got):
    """Per array: '' (as written) or what differs."""
    want = row["expected"]
    results = {}
    if row["kind"] == "labels":
        column = next(iter(got.arrays.values()), None) if len(got.arrays) == 1 else got.arrays.get("boundary")
        results["boundary"] = compare("boundary", want["boundary"], column)
        if column is not None and len(column) == len(want["boundary"]) - 1:
            results["boundary"] += " (the first line taken as a header)"
        return results
    if row["kind"] == "mesh":
        triangles = want["triangles"]
        theirs = np.asarray(got.cells) if got.cells else np.zeros((0, 3), int)
        if theirs.ndim != 2 or theirs.shape != triangles.shape:
            return {"triangles": f"{len(theirs)} cells for {len(triangles)} triangles"}
        corners = (triangles.ravel(), theirs.ravel().astype(np.int64))  # vertex order may differ (OBJ)
        results["positions"] = check_positions(want["positions"][corners[0]], np.asarray(got.points)[corners[1]])
        for name in want:
            if name in ("positions", "triangles"):
                continue
            values = lookup(got.arrays, name, want[name].reshape(len(want[name]), -1).shape[1])
            results[name] = "missing" if values is None else compare(name, want[name], values, corners)
        return results
    if row["kind"] == "curves":
        results["positions"] = check_positions(want["positions"], got.points)
        sizes, first = row["sizes"], np.cumsum([0] + row["sizes"][:-1])
        if pathlib.Path(row["file"]).suffix == ".vtk":
            cells = [[f + i, f + (i + 1) % k] for f, k in zip(first, sizes) for i in range(k)]
        else:
            cells = [list(range(f, f + k)) + [f] for f, k in zip(first, sizes)]
        theirs = [list(map(int, c)) for c in (got.cells or [])]
        results["cells"] = "" if theirs == cells else f"{len(theirs)} cells, not the {len(cells)} written"
        for name in want:
            if name != "positions":
                results[name] = compare(name, want[name], got.cell_arrays.get(name))
        return results
    results["positions"] = check_positions(want["positions"], got.points)
    for name, values in want.items():
        if name != "positions":
            results[name] = compare(name, values, lookup(got.arrays, name, values.reshape(len(values), -1).shape[1]))
    return results


def summarise(results):
    bad = {name: why for name, why in results.items() if why}
    if not bad:
        return "✓", ""
    grouped = {}  # arrays with the same problem named together (a PLY's nx, ny, nz)
    for name, why in bad.items():
        grouped.setdefault(why, []).append(name)
    parts = [f"{', '.join(names)} {why}" for why, names in grouped.items() if why != "missing"]
    if "missing" in grouped:
        parts.append(f"no {', '.join(grouped['missing'])}")
    return "✗", "; ".join(parts)


def matrix_rows(reader, written):
    """The reader's rows, one per format, as they are found (a reader that crashes leaves those before)."""
    version = reader_version(reader)
    for row in written:
        entry = {"reader": reader, "format": row["row"], "version": version}
        if row["kind"] == "drawing":
            entry.update(status="—", why="a drawing, for a browser")
        else:
            try:
                got = READ[reader](row)
                results = check(row, got)
                entry["status"], entry["why"] = summarise(results)
                entry["arrays"] = {name: why or "ok" for name, why in results.items()}
                if got.note and "missing" in results.values():
                    entry["why"] += f" ({got.note})"
            except Unsupported as e:
                entry.update(status="—", why=str(e))
            except Misread as e:
                entry.update(status="✗", why=str(e))
            except Exception as e:  # noqa: BLE001 - a reader that fails on the file is the finding
                entry.update(status="✗", why=f"fails: {type(e).__name__}: {str(e).strip()[:160]}")
        yield entry
    for row, why in NOT_YET.items():
        yield {"reader": reader, "format": row, "version": version, "status": "not yet", "why": why}


# ---------------------------------------------------------------------------------------------------
# The docs: docs/reader_matrix.json (every reader's rows) and its table in docs/readers.md.

def table(rows):
    readers = [r for r in READERS if any(row["reader"] == r for row in rows)]
    formats = list(dict.fromkeys(row["format"] for row in rows))
    cell = {(row["format"], row["reader"]): row for row in rows}
    versions = {row["reader"]: row["version"] for row in rows}
    lines = ["| brink writes | " + " | ".join(versions[r] for r in readers) + " |",
             "|---|" + "---|" * len(readers)]
    for f in formats:
        cells = []
        for r in readers:
            row = cell.get((f, r))
            if row is None:
                cells.append("not run")
            else:
                cells.append(row["status"] + (f": {row['why']}" if row.get("why") else ""))
        lines.append(f"| {f} | " + " | ".join(c.replace("|", "/") for c in cells) + " |")
    return "\n".join(lines)


def render(text, rows):
    start, end = text.index(BEGIN) + len(BEGIN), text.index(END)
    return text[:start] + "\n" + table(rows) + "\n" + text[end:]


def docs(paths, check_only):
    stored = json.loads(DOCS_JSON.read_text()) if DOCS_JSON.exists() else []
    fresh = [json.loads(line) for p in paths for line in pathlib.Path(p).read_text().splitlines() if line.strip()]
    replaced = {row["reader"] for row in fresh}
    rows = [row for row in stored if row["reader"] not in replaced] + fresh
    rows.sort(key=lambda row: READERS.index(row["reader"]))
    text = DOCS_MD.read_text(encoding="utf-8")
    new = render(text, rows)
    if check_only:
        if new != text:
            print(f"{DOCS_MD}: its table is not {DOCS_JSON.name}; run scripts/reader_matrix.py --docs")
            return 1
        return 0
    DOCS_JSON.write_text(json.dumps(rows, ensure_ascii=False, indent=0) + "\n", encoding="utf-8")
    DOCS_MD.write_text(new, encoding="utf-8")
    return 0


def broken_cells(rows):
    """The cells docs/reader_matrix.json marks ✓ for the readers of `rows` that `rows` do not."""
    fresh = {(row["reader"], row["format"]): row for row in rows}
    readers = {row["reader"] for row in rows}
    broken = []
    for row in json.loads(DOCS_JSON.read_text(encoding="utf-8")):
        if row["reader"] in readers and row["status"] == "✓":
            now = fresh.get((row["reader"], row["format"]))
            if now is None or now["status"] != "✓":
                broken.append(f"{row['reader']} / {row['format']}: {now['why'] if now else 'no longer written'}")
    return broken


def written_files(work):
    """Writes the outputs with this interpreter's brink, or with BRINK_PYTHON's where it has none."""
    try:
        import brink  # noqa: F401
    except ImportError:
        python = os.environ.get("BRINK_PYTHON", "/usr/bin/python3")
        env = {k: v for k, v in os.environ.items() if k != "PYTHONHOME"}
        subprocess.run([python, __file__, "--write-only", str(work)], check=True, env=env)
    else:
        write_all(work)
    return load_written(work)


def main(argv):
    for stream in (sys.stdout, sys.stderr):  # ✓ and — whatever the locale (CTest's is ASCII)
        if hasattr(stream, "reconfigure"):  # pvpython's streams are VTK's, which write UTF-8 as is
            stream.reconfigure(encoding="utf-8")
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--reader", nargs="+", choices=READERS)
    parser.add_argument("--work", help="folder for the files (default: a temporary one)")
    parser.add_argument("--write-only", metavar="DIR", help=argparse.SUPPRESS)
    parser.add_argument("--docs", nargs="*", metavar="ROWS.jsonl",
                        help="merge these rows into docs/reader_matrix.json and write docs/readers.md")
    parser.add_argument("--check", action="store_true", help="with --docs: exit 1 when docs/readers.md is stale")
    parser.add_argument("--check-docs", action="store_true",
                        help="with --reader: exit 1 naming each cell docs/readers.md marks ✓ that is not")
    args = parser.parse_args(argv)
    if args.write_only:
        write_all(args.write_only)
        return 0
    if args.docs is not None:
        return docs(args.docs, args.check)
    if not args.reader:
        parser.error("--reader or --docs")
    with tempfile.TemporaryDirectory(prefix="brink-readers-") as scratch:
        work = pathlib.Path(args.work or scratch)
        work.mkdir(parents=True, exist_ok=True)
        written = written_files(work)
        rows = []
        for reader in args.reader:
            for entry in matrix_rows(reader, written):
                print(json.dumps(entry, ensure_ascii=False), flush=True)
                rows.append(entry)
    broken = broken_cells(rows) if args.check_docs else []
    for cell in broken:
        print(f"reader_matrix: docs/readers.md says ✓, but {cell}", file=sys.stderr)
    return 1 if broken else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
