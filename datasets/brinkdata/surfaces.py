"""Closed triangle surfaces: reading STL / OBJ / PLY / the npm `bunny` module, writing binary STL,
and the few measures the volume generators need (edge length, enclosed volume, watertightness)."""

import json
import os
import re
import struct

import numpy as np


def read_surface(path):
    """Returns (vertices (n,3) float64, triangles (m,3) int64) with shared vertices merged."""
    ext = os.path.splitext(str(path))[1].lower()
    if ext == ".stl":
        vertices, triangles = read_stl(path)
    elif ext == ".obj":
        vertices, triangles = read_obj(path)
    elif ext == ".ply":
        vertices, triangles = read_ply_mesh(path)
    elif ext in (".js", ".json"):
        vertices, triangles = read_positions_cells(path)
    else:
        raise ValueError("unknown surface format %r (use .stl, .obj, .ply, .json or .js)" % ext)
    if len(triangles) == 0:
        raise ValueError("%s: no triangles" % path)
    return merge_duplicate_vertices(vertices, triangles)


def surface_label(path):
    """Short name of a surface file for provenance notes; the npm module is named by package."""
    name = os.path.basename(str(path))
    if name == "index.js":
        return "npm %s/index.js" % os.path.basename(os.path.dirname(os.path.abspath(str(path))))
    return name


def read_stl(path):
    with open(path, "rb") as f:
        data = f.read()
    # Binary STL: 80-byte header, uint32 count, 50 bytes per triangle. Some binary files start with
    # "solid" too, so trust the size check first.
    if len(data) >= 84:
        (n,) = struct.unpack_from("<I", data, 80)
        if len(data) == 84 + 50 * n:
            rec = np.frombuffer(data, dtype=np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)),
                                                      ("a", "<u2")]), count=n, offset=84)
            corners = rec["v"].astype(np.float64).reshape(-1, 3)
            return corners, np.arange(3 * n).reshape(-1, 3)
    text = data.decode("ascii", errors="replace")
    coords = re.findall(r"vertex\s+(\S+)\s+(\S+)\s+(\S+)", text)
    if len(coords) % 3:
        raise ValueError("%s: ascii STL with %d vertices, not a multiple of 3"
                         % (path, len(coords)))
    corners = np.array(coords, dtype=np.float64).reshape(-1, 3)
    return corners, np.arange(len(corners)).reshape(-1, 3)


def read_obj(path):
    vertices, triangles = [], []
    with open(path) as f:
        for line in f:
            parts = line.split()
            if not parts:
                continue
            if parts[0] == "v":
                vertices.append([float(c) for c in parts[1:4]])
            elif parts[0] == "f":
                # "f 1/2/3 4//6 -1": keep the vertex index, resolve negative (relative) indices.
                idx = [int(p.split("/")[0]) for p in parts[1:]]
                idx = [i - 1 if i > 0 else len(vertices) + i for i in idx]
                for k in range(1, len(idx) - 1):  # fan-triangulate polygons
                    triangles.append([idx[0], idx[k], idx[k + 1]])
    return np.array(vertices, dtype=np.float64), np.array(triangles, dtype=np.int64).reshape(-1, 3)


_PLY_TYPES = {"char": "i1", "int8": "i1", "uchar": "u1", "uint8": "u1", "short": "i2",
              "int16": "i2", "ushort": "u2", "uint16": "u2", "int": "i4", "int32": "i4",
              "uint": "u4", "uint32": "u4", "float": "f4", "float32": "f4", "double": "f8",
              "float64": "f8"}


def read_ply_mesh(path, need_faces=True):
    """Vertices (x, y, z) and triangulated faces of an ascii or binary PLY."""
    with open(path, "rb") as f:
        data = f.read()
    end = data.find(b"end_header")
    if not data.startswith(b"ply") or end < 0:
        raise ValueError("%s: not a PLY file" % path)
    body_start = data.index(b"\n", end) + 1
    fmt, elements = None, []
    for line in data[:end].decode("ascii").splitlines():
        p = line.split()
        if not p or p[0] in ("comment", "obj_info"):
            continue
        if p[0] == "format":
            fmt = p[1]
        elif p[0] == "element":
            elements.append((p[1], int(p[2]), []))
        elif p[0] == "property":
            if p[1] == "list":
                elements[-1][2].append((p[4], ("list", _PLY_TYPES[p[2]], _PLY_TYPES[p[3]])))
            else:
                elements[-1][2].append((p[2], _PLY_TYPES[p[1]]))
    if fmt == "ascii":
        return _ply_ascii(data[body_start:], elements, path)
    if fmt not in ("binary_little_endian", "binary_big_endian"):
        raise ValueError("%s: unsupported PLY format %r" % (path, fmt))
    order = "<" if fmt == "binary_little_endian" else ">"
    offset, vertices, faces = body_start, None, []
    for name, count, props in elements:
        if all(not isinstance(t, tuple) for _, t in props):
            dtype = np.dtype([(n, order + t) for n, t in props])
            arr = np.frombuffer(data, dtype=dtype, count=count, offset=offset)
            offset += count * dtype.itemsize
            if name == "vertex":
                vertices = np.column_stack([arr["x"], arr["y"], arr["z"]]).astype(np.float64)
        elif name == "face" and need_faces:
            offset, faces = _ply_binary_faces(data, offset, count, props, order)
        else:
            break  # a list element we do not need: stop, everything we need came before it
    if vertices is None:
        raise ValueError("%s: no vertex element" % path)
    return vertices, _triangulate(faces)


def _ply_binary_faces(data, offset, count, props, order):
    if len(props) != 1:
        raise ValueError("PLY faces with properties besides the index list are not supported")
    _, (_, count_t, index_t) = props[0]
    ct, it = np.dtype(order + count_t), np.dtype(order + index_t)
    # Fast path when every face is a triangle (the common case): one structured read.
    rec = np.dtype([("n", ct), ("i", it, (3,))])
    if offset + count * rec.itemsize <= len(data):
        arr = np.frombuffer(data, dtype=rec, count=count, offset=offset)
        if np.all(arr["n"] == 3):
            return offset + count * rec.itemsize, arr["i"].astype(np.int64)
    faces = []
    for _ in range(count):
        n = int(np.frombuffer(data, dtype=ct, count=1, offset=offset)[0])
        offset += ct.itemsize
        faces.append(np.frombuffer(data, dtype=it, count=n, offset=offset).astype(np.int64))
        offset += n * it.itemsize
    return offset, faces


def _ply_ascii(body, elements, path):
    tokens = body.decode("ascii").split()
    pos, vertices, faces = 0, None, []
    for name, count, props in elements:
        rows = []
        for _ in range(count):
            row = {}
            for pname, ptype in props:
                if isinstance(ptype, tuple):
                    n = int(tokens[pos])
                    row[pname] = [int(t) for t in tokens[pos + 1:pos + 1 + n]]
                    pos += 1 + n
                else:
                    row[pname] = float(tokens[pos])
                    pos += 1
            rows.append(row)
        if name == "vertex":
            vertices = np.array([[r["x"], r["y"], r["z"]] for r in rows], dtype=np.float64)
        elif name == "face":
            key = [p for p, t in props if isinstance(t, tuple)][0]
            faces = [np.array(r[key], dtype=np.int64) for r in rows]
    if vertices is None:
        raise ValueError("%s: no vertex element" % path)
    return vertices, _triangulate(faces)


def _triangulate(faces):
    if isinstance(faces, np.ndarray):
        return faces.reshape(-1, 3)
    tris = [[f[0], f[k], f[k + 1]] for f in faces for k in range(1, len(f) - 1)]
    return np.array(tris, dtype=np.int64).reshape(-1, 3)


def read_positions_cells(path):
    """The npm `bunny` module (`exports.positions=[...];exports.cells=[...]`) or a JSON object with
    the same two keys."""
    with open(path) as f:
        text = f.read()
    if str(path).endswith(".json"):
        obj = json.loads(text)
        positions, cells = obj["positions"], obj["cells"]
    else:
        found = {}
        for key in ("positions", "cells"):
            m = re.search(r"exports\.%s\s*=\s*(\[.*?\]\])" % key, text, re.S)
            if not m:
                raise ValueError("%s: no exports.%s array" % (path, key))
            found[key] = json.loads(m.group(1))
        positions, cells = found["positions"], found["cells"]
    return np.array(positions, dtype=np.float64), np.array(cells, dtype=np.int64)


def merge_duplicate_vertices(vertices, triangles):
    """Shares bit-identical vertices (STL stores three per triangle) and drops unused ones."""
    unique, inverse = np.unique(vertices, axis=0, return_inverse=True)
    tris = inverse.reshape(-1)[triangles]
    a, b, c = tris.T
    degenerate = (a == b) | (b == c) | (c == a)
    return unique, tris[~degenerate]


def write_stl(path, vertices, triangles):
    """Binary STL (float32 corners), the format gmsh merges most reliably."""
    corners = vertices[triangles]
    normals = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
    lengths = np.linalg.norm(normals, axis=1, keepdims=True)
    normals = normals / np.where(lengths > 0, lengths, 1.0)
    rec = np.zeros(len(triangles), dtype=np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)),
                                                    ("a", "<u2")]))
    rec["n"], rec["v"] = normals, corners
    with open(path, "wb") as f:
        f.write(b"brink datasets binary STL".ljust(80, b" "))
        f.write(struct.pack("<I", len(triangles)))
        f.write(rec.tobytes())


def write_obj(path, vertices, triangles, comment):
    """Wavefront OBJ, coordinates to the bit (%.17g): the reference meshes the accuracy scripts read."""
    with open(path, "w") as out:
        out.write("# %s\n" % comment)
        for v in vertices:
            out.write("v %.17g %.17g %.17g\n" % tuple(v))
        for t in triangles:
            out.write("f %d %d %d\n" % tuple(int(i) + 1 for i in t))


def unique_edges(triangles):
    e = np.concatenate([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]])
    return np.unique(np.sort(e, axis=1), axis=0)


def mean_edge_length(vertices, triangles):
    """Average over the distinct edges (each shared edge counted once)."""
    e = unique_edges(triangles)
    return float(np.linalg.norm(vertices[e[:, 0]] - vertices[e[:, 1]], axis=1).mean())


def enclosed_volume(vertices, triangles):
    """Signed volume by the divergence theorem: positive when the normals point outwards."""
    a, b, c = (vertices[triangles[:, k]] for k in range(3))
    return float(np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6.0)


def is_closed_manifold(triangles):
    """Every edge shared by exactly two triangles, used in opposite directions (consistently
    oriented)."""
    directed = np.concatenate([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]])
    undirected = np.unique(np.sort(directed, axis=1), axis=0, return_counts=True)[1]
    directed_unique = np.unique(directed, axis=0)
    return bool(np.all(undirected == 2) and len(directed_unique) == len(directed))


def midpoint_subdivide(vertices, triangles):
    """Each triangle into four (edge midpoints); the shape is unchanged, edges halve."""
    e = unique_edges(triangles)
    key = {tuple(k): len(vertices) + i for i, k in enumerate(e.tolist())}
    mids = 0.5 * (vertices[e[:, 0]] + vertices[e[:, 1]])
    def m(a, b):
        return np.array([key[(min(x, y), max(x, y))] for x, y in zip(a, b)], dtype=np.int64)
    t0, t1, t2 = triangles.T
    m01, m12, m20 = m(t0, t1), m(t1, t2), m(t2, t0)
    new = np.concatenate([np.stack([t0, m01, m20], 1), np.stack([t1, m12, m01], 1),
                          np.stack([t2, m20, m12], 1), np.stack([m01, m12, m20], 1)])
    return np.concatenate([vertices, mids]), new


def loop_subdivide(vertices, triangles, levels):
    """Loop's subdivision, `levels` times (Open3D's subdivide_loop): each level splits every
    triangle into four and moves every vertex towards the smooth limit surface, so the input's
    creases round off (the npm bunny's ear rims and base rim are 100-130 degree edges between
    2.5 rho faces). A reference that creased lies beyond its own particles there."""
    import open3d as o3d  # only this generator option needs it
    mesh = o3d.geometry.TriangleMesh(o3d.utility.Vector3dVector(np.asarray(vertices, dtype=np.float64)),
                                     o3d.utility.Vector3iVector(np.asarray(triangles, dtype=np.int32)))
    mesh = mesh.subdivide_loop(number_of_iterations=int(levels))
    return np.asarray(mesh.vertices, dtype=np.float64), np.asarray(mesh.triangles, dtype=np.int64)


def largest_dihedral_degrees(vertices, triangles):
    """The largest angle between the normals of two triangles sharing an edge (0: flat)."""
    a, b, c = (vertices[triangles[:, k]] for k in range(3))
    n = np.cross(b - a, c - a)
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    directed = np.concatenate([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]])
    owner = np.tile(np.arange(len(triangles)), 3)
    key = np.sort(directed, axis=1)
    order = np.lexsort((key[:, 1], key[:, 0]))
    pairs = owner[order].reshape(-1, 2)  # a closed manifold: each edge twice, side by side
    cosines = np.einsum("ij,ij->i", n[pairs[:, 0]], n[pairs[:, 1]])
    return float(np.degrees(np.arccos(np.clip(cosines.min(), -1.0, 1.0))))
