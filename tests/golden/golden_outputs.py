#!/usr/bin/python3
"""Every subcommand's outputs on the bundled data, compared byte for byte with the ones recorded in
tests/golden/outputs.sha256: a refactoring that changes any output by a bit fails here, naming the
command. A change that is meant (a better surface, a new header line) is recorded again with --update,
and the diff of outputs.sha256 then shows in review exactly which outputs it changed.

    golden_outputs.py BRINK [--update]

Files are compared whole. What a run prints (timings) is not, except the JSON of eval and compare with
their "seconds" removed. Results do not depend on the thread count (tests assert that elsewhere), so
--threads 2 is fixed only to keep the run light.
"""
import hashlib
import json
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
RECORD = os.path.join(HERE, "outputs.sha256")
BUNNY = ("data/bunny_volume_14k.ply", "0.30269443325815193")
DAM_2D = ("data/dam_break_2d_t0.4.xyz", "0.038973316441317865")
VORTEX = ("data/sandim_vortex_frame100.dat", "0.022105")
ZALESAK = ("data/zalesak_turn1.xyz", "0.017061755926470475")

# name: (arguments, the outputs it writes in the scratch folder; "stdout.json" is its JSON, timings out)
RUNS = {
    "detect_hpr_3d": (["detect", BUNNY[0], "--rho", BUNNY[1], "-o", "d.ply", "--viewpoints", "v.ply"],
                      ["d.ply", "v.ply"]),
    "detect_2d_text": (["detect", VORTEX[0], "--rho", VORTEX[1], "-o", "d.txt"], ["d.txt"]),
    "detect_2d_vtk": (["detect", DAM_2D[0], "--rho", DAM_2D[1], "-o", "d.vtk"], ["d.vtk"]),
    "detect_normals_formats": (
        ["detect", BUNNY[0], "--rho", BUNNY[1], "--normals", "-o", "d.vtu"], ["d.vtu"]),
    "detect_vtp": (["detect", BUNNY[0], "--rho", BUNNY[1], "--normals", "-o", "d.vtp"], ["d.vtp"]),
    "detect_csv": (["detect", BUNNY[0], "--rho", BUNNY[1], "--normals", "-o", "d.csv"], ["d.csv"]),
    "detect_xyz": (["detect", BUNNY[0], "--rho", BUNNY[1], "-o", "d.xyz"], ["d.xyz"]),
    "detect_bgeo": (["detect", BUNNY[0], "--rho", BUNNY[1], "-o", "d.bgeo"], ["d.bgeo"]),
    "detect_legacy_vtk": (["detect", BUNNY[0], "--rho", BUNNY[1], "--normals", "-o", "d.vtk"], ["d.vtk"]),
    "detect_exact": (["detect", BUNNY[0], "--rho", BUNNY[1], "--method", "exact", "-o", "d.ply"], ["d.ply"]),
    "detect_muller": (["detect", BUNNY[0], "--rho", BUNNY[1], "--method", "muller", "-o", "d.ply"], ["d.ply"]),
    "detect_he": (["detect", BUNNY[0], "--rho", BUNNY[1], "--method", "he", "-o", "d.ply"], ["d.ply"]),
    "detect_orthmann": (["detect", BUNNY[0], "--rho", BUNNY[1], "--method", "orthmann", "-o", "d.ply"],
                        ["d.ply"]),
    "detect_marrone": (["detect", BUNNY[0], "--rho", BUNNY[1], "--method", "marrone", "-o", "d.ply"],
                       ["d.ply"]),
    "detect_rho_auto": (["detect", ZALESAK[0], "--rho", "auto", "-o", "d.ply"], ["d.ply"]),
    "eval": (["eval", BUNNY[0], "--rho", BUNNY[1], "--json", "-o", "e.ply"], ["e.ply", "stdout.json"]),
    "compare": (["compare", DAM_2D[0], "--rho", DAM_2D[1], "--json"], ["stdout.json"]),
    "reconstruct_3d_ply": (["reconstruct", BUNNY[0], "--rho", BUNNY[1], "-o", "s.ply"], ["s.ply"]),
    "reconstruct_3d_vtp_normals": (
        ["reconstruct", BUNNY[0], "--rho", BUNNY[1], "--normals", "-o", "s.vtp"], ["s.vtp"]),
    "reconstruct_3d_obj": (["reconstruct", BUNNY[0], "--rho", BUNNY[1], "-o", "s.obj"], ["s.obj"]),
    "reconstruct_3d_stl": (["reconstruct", BUNNY[0], "--rho", BUNNY[1], "-o", "s.stl"], ["s.stl"]),
    "reconstruct_3d_vtk_smooth": (
        ["reconstruct", BUNNY[0], "--rho", BUNNY[1], "--smooth", "10", "-o", "s.vtk"], ["s.vtk"]),
    "reconstruct_3d_imls": (["reconstruct", BUNNY[0], "--rho", BUNNY[1], "--surface", "imls", "-o", "s.ply"],
                            ["s.ply"]),
    "reconstruct_3d_colorfield": (
        ["reconstruct", BUNNY[0], "--rho", BUNNY[1], "--surface", "colorfield", "-o", "s.ply"], ["s.ply"]),
    "reconstruct_2d_svg": (["reconstruct", ZALESAK[0], "--rho", ZALESAK[1], "-o", "c.svg"], ["c.svg"]),
    "reconstruct_2d_vtk": (["reconstruct", DAM_2D[0], "--rho", DAM_2D[1], "-o", "c.vtk"], ["c.vtk"]),
    "reconstruct_2d_rbf": (
        ["reconstruct", VORTEX[0], "--rho", VORTEX[1], "--curve-field", "rbf", "-o", "c.vtp"], ["c.vtp"]),
}


def without_seconds(value):
    if isinstance(value, dict):
        return {k: without_seconds(v) for k, v in value.items() if k != "seconds"}
    if isinstance(value, list):
        return [without_seconds(v) for v in value]
    return value


def digests(brink):
    found = {}
    for name, (arguments, outputs) in RUNS.items():
        with tempfile.TemporaryDirectory() as scratch:
            command = [brink] + [os.path.join(ROOT, a) if a.startswith("data/") else a for a in arguments]
            run = subprocess.run(command + ["--threads", "2"], cwd=scratch, capture_output=True, text=True,
                                 env=dict(os.environ, OMP_WAIT_POLICY="PASSIVE"))
            if run.returncode != 0:
                raise SystemExit(f"{name}: {' '.join(arguments)} exited {run.returncode}:\n{run.stderr}")
            for output in outputs:
                if output == "stdout.json":
                    data = json.dumps(without_seconds(json.loads(run.stdout)), sort_keys=True).encode()
                else:
                    with open(os.path.join(scratch, output), "rb") as f:
                        data = f.read()
                found[f"{name}/{output}"] = hashlib.sha256(data).hexdigest()
    return found


def main():
    if len(sys.argv) < 2:
        raise SystemExit(__doc__)
    found = digests(os.path.abspath(sys.argv[1]))
    if "--update" in sys.argv[2:]:
        with open(RECORD, "w") as f:
            for key in sorted(found):
                f.write(f"{found[key]}  {key}\n")
        print(f"recorded {len(found)} outputs in {os.path.relpath(RECORD, ROOT)}")
        return
    recorded = {}
    with open(RECORD) as f:
        for line in f:
            digest, key = line.split()
            recorded[key] = digest
    changed = sorted(k for k in found if recorded.get(k) != found[k])
    gone = sorted(k for k in recorded if k not in found)
    for key in changed:
        print(f"changed: {key} ({' '.join(RUNS[key.split('/')[0]][0])})")
    for key in gone:
        print(f"no longer made: {key}")
    if changed or gone:
        print(f"{len(changed) + len(gone)} of {len(recorded)} outputs differ from tests/golden/outputs.sha256. "
              "If the change is meant: tests/golden/golden_outputs.py BUILD/bin/brink --update")
        sys.exit(1)
    print(f"{len(found)} outputs byte-identical to tests/golden/outputs.sha256")


if __name__ == "__main__":
    main()
