#!/usr/bin/python3
"""Reading a .pvtu of many small pieces against the same particles as one .vtu (issue 27: the pieces'
attributes were copied whole per piece, 1,000 pieces x 125 particles x 8 arrays took 8-60 s).
Prints both times and their ratio (target: at most 3x). Usage: bench/pvtu_pieces.py BRINK [PIECES]"""
import pathlib
import subprocess
import sys
import tempfile
import time

import numpy as np


def write_vtu(path, points, arrays):
    n = len(points)
    data = "".join(f'<DataArray type="Float64" Name="{name}" format="ascii">{" ".join(map(repr, values))}'
                   "</DataArray>" for name, values in arrays.items())
    path.write_text(
        '<?xml version="1.0"?><VTKFile type="UnstructuredGrid" version="1.0" byte_order="LittleEndian">'
        f'<UnstructuredGrid><Piece NumberOfPoints="{n}" NumberOfCells="0"><PointData>{data}</PointData>'
        '<Points><DataArray type="Float64" NumberOfComponents="3" format="ascii">'
        f'{" ".join(map(repr, points.ravel()))}</DataArray></Points><Cells>'
        '<DataArray type="Int64" Name="connectivity" format="ascii"></DataArray>'
        '<DataArray type="Int64" Name="offsets" format="ascii"></DataArray>'
        '<DataArray type="UInt8" Name="types" format="ascii"></DataArray></Cells></Piece></UnstructuredGrid>'
        "</VTKFile>")


def best_of(command, runs=3):
    times = []
    for _ in range(runs):
        start = time.perf_counter()
        subprocess.run(command, check=True)
        times.append(time.perf_counter() - start)
    return min(times)


def main():
    brink, pieces = sys.argv[1], int(sys.argv[2]) if len(sys.argv) > 2 else 1000
    rng = np.random.default_rng(0)
    with tempfile.TemporaryDirectory() as scratch:
        folder = pathlib.Path(scratch)
        (folder / "q").mkdir()
        for p in range(pieces):
            points = rng.random((125, 3)) + [p % 10, p // 10 % 10, p // 100]
            write_vtu(folder / f"q/q_{p}.vtu", points, {f"a{k}": rng.random(125) for k in range(8)})
        index = "".join(f'<Piece Source="q/q_{p}.vtu"/>' for p in range(pieces))
        declared = "".join(f'<PDataArray type="Float64" Name="a{k}"/>' for k in range(8))
        (folder / "q.pvtu").write_text(
            '<?xml version="1.0"?><VTKFile type="PUnstructuredGrid" version="1.0" byte_order="LittleEndian">'
            f'<PUnstructuredGrid GhostLevel="0"><PPointData>{declared}</PPointData><PPoints>'
            f'<PDataArray type="Float64" NumberOfComponents="3"/></PPoints>{index}</PUnstructuredGrid></VTKFile>')
        run = [brink, "detect", "--rho", "0.2", "-q", "--threads", "2"]
        subprocess.run(run + [str(folder / "q.pvtu"), "-o", str(folder / "one.vtu")], check=True)
        joined = best_of(run + [str(folder / "q.pvtu"), "-o", str(folder / "a.vtu")])
        single = best_of(run + [str(folder / "one.vtu"), "-o", str(folder / "b.vtu")])
        print(f"{pieces} pieces x 125 particles x 8 arrays: .pvtu {joined:.3f} s, one .vtu {single:.3f} s, "
              f"ratio {joined / single:.2f} (target <= 3)")


if __name__ == "__main__":
    main()
