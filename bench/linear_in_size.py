#!/usr/bin/python3
"""Inputs whose time once grew faster than their size (issue 27 #10): a PySPH .npz whose 'properties'
dict has K keys (a lookup per key over all keys: 100K keys 46.9 s, 300K > 120 s), and the exact method
on the 125 sites of a 5^3 lattice, each k times (each twin's cell clipped by k copies of every
neighbour: k = 200 took 27.3 s, k = 500 > 117 s). Prints the seconds per size: linear growth is the
target. Usage: bench/linear_in_size.py BRINK"""
import io
import pathlib
import subprocess
import sys
import tempfile
import time
import zipfile

import numpy as np


def npy_object(obj):
    array = np.empty((), dtype=object)
    array[()] = obj
    out = io.BytesIO()
    np.save(out, array, allow_pickle=True)
    return out.getvalue()


def seconds(command):
    start = time.perf_counter()
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
    return time.perf_counter() - start


def main():
    brink = sys.argv[1]
    sites = np.indices((5, 5, 5)).reshape(3, -1).T.astype(float)
    with tempfile.TemporaryDirectory() as folder:
        folder = pathlib.Path(folder)
        for keys in (20_000, 100_000, 300_000):
            arrays = {"x": sites[:, 0].copy(), "y": sites[:, 1].copy(), "z": sites[:, 2].copy()}
            properties = {f"p{i}": {"stride": 1} for i in range(keys)}
            path = folder / f"keys{keys}.npz"
            with zipfile.ZipFile(path, "w") as archive:
                archive.writestr("particles.npy", npy_object({"fluid": {"arrays": arrays,
                                                                         "properties": properties}}))
            took = seconds([brink, "detect", path, "-o", folder / "o.txt", "--rho", "1.5", "-q"])
            print(f"npz, {keys:>7} properties keys: {took:6.2f} s")
        for k in (20, 100, 200, 500):
            path = folder / f"sites{k}.xyz"
            np.savetxt(path, np.tile(sites, (k, 1)))
            took = seconds([brink, "detect", path, "-o", folder / "o.txt", "--rho", "1", "--method", "exact",
                            "-q"])
            print(f"exact, 125 sites x {k:>3} ({125 * k:>6} particles): {took:6.2f} s")


if __name__ == "__main__":
    main()
