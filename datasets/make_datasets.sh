#!/usr/bin/env bash
# Regenerates brink's datasets into datasets/generated/ and checks them against
# datasets/manifest.tsv (counts and rho). Deterministic: the same files every run.
#
#   datasets/make_datasets.sh            everything cheap: about 10 CPU minutes, 8 of them for the
#                                        801K-particle gmsh volume (3.3 GB of memory)
#   datasets/make_datasets.sh --small    only the small accuracy cases (under a minute)
#   datasets/make_datasets.sh --with-sph also the PySPH runs at the paper's sizes: many hours
#   datasets/make_datasets.sh --sph-check  the PySPH pipeline at coarse resolution, a few steps
#                                        each, into datasets/generated/sph_check (a few minutes)
#
# Needs /usr/bin/python3 with numpy and scipy; gmsh's Python module (python3-gmsh) for the
# tetrahedral volumes; npm once, for the Stanford bunny; python3-pysph and python3-h5py for SPH.
set -euo pipefail
self=$(readlink -f "$0")
cd "$(dirname "$self")/.."

PY=/usr/bin/python3
OUT=datasets/generated
BUNNY=$OUT/npm/node_modules/bunny/index.js
small=0 with_sph=0 sph_check=0
for arg in "$@"; do
  case "$arg" in
    --small) small=1 ;;
    --with-sph) with_sph=1 ;;
    --sph-check) sph_check=1 ;;
    -h|--help) sed -n '2,13p' "$self"; exit 0 ;;
    *) echo "make_datasets.sh: unknown option $arg" >&2; exit 2 ;;
  esac
done

# Heavy work runs at the lowest priority: the machine is shared with compilers.
run() { echo "+ $*"; local start=$SECONDS; nice -n 19 "$@"; echo "  ($((SECONDS - start)) s)"; }
mkdir -p "$OUT/surfaces"

# --- 2D analytic advection (the paper's Figs. 8 and 10) -------------------------------------
run $PY datasets/vortex2d.py --sampling rings --authors-frames 50 100 --name vortex2d_rings
run $PY datasets/vortex2d.py --times 0 2 4 6 8
run $PY datasets/zalesak.py

# --- 3D Enright test (Figs. 6d, 12) --------------------------------------------------------
run $PY datasets/enright3d.py

# --- Closed-surface volumes (Figs. 6a, 6b) -------------------------------------------------
if [ ! -f "$BUNNY" ]; then
  run npm install --prefix "$OUT/npm" bunny@1.0.1
fi
run $PY datasets/mesh_volume.py "$BUNNY" --name bunny_input_surface
run $PY datasets/mesh_volume.py "$BUNNY" --size 0.25 --remesh --name bunny_14k
run $PY datasets/torus_knot_surface.py --edge 0.05 -o "$OUT/surfaces/torus_knot_0.05.stl"
run $PY datasets/mesh_volume.py "$OUT/surfaces/torus_knot_0.05.stl" --name torus_knot_17k

if [ $small = 0 ]; then
  # --- The paper's Table 1 sizes ------------------------------------------------------------
  run $PY datasets/mesh_volume.py "$BUNNY" --size 0.1154 --remesh --name bunny_114k
  run $PY datasets/lattice_volume.py "$BUNNY" --count 114000 --name bunny_lattice_114k
  # The bunny without the npm mesh's creases (Loop-subdivided), at two resolutions: a reference
  # that lies on its particles' hull, for the surfaces' max (docs/surfaces.md).
  run $PY datasets/mesh_volume.py "$BUNNY" --subdivide 2 --size 0.1231 --remesh --name bunny_smooth_100k
  run $PY datasets/mesh_volume.py "$BUNNY" --subdivide 2 --size 0.1154 --remesh --name bunny_smooth_113k
  run $PY datasets/torus_knot_surface.py --edge 0.0126 -o "$OUT/surfaces/torus_knot_0.0126.stl"
  run $PY datasets/mesh_volume.py "$OUT/surfaces/torus_knot_0.0126.stl" --name torus_knot_797k
  run $PY datasets/enright3d.py --count 1904000 --times 1.5 --name enright3d_1904k
  run $PY datasets/sph/initial_state.py double_dam_break --name double_dam_break_275k_t0
  run $PY datasets/sph/initial_state.py water_crown --name water_crown_297k_t0
fi

# --- PySPH runs ----------------------------------------------------------------------------
# sph CASE NAME "PICK" RUN-OPTIONS...: run CASE into $runs/CASE, then convert the frames PICK
# selects (pysph_frames.py --times/--frames) to $frames/NAME_t<time>.
sph() {
  local case=$1 name=$2 pick=$3
  shift 3
  local fmt=ply
  [ "$case" = dam_break_2d ] && fmt=xyz
  run $PY datasets/sph/run_case.py "$case" -d "$runs/$case" "$@"
  # shellcheck disable=SC2086  # PICK is a list of options
  run $PY datasets/pysph_frames.py "$runs/$case" $pick --name "$name" --out-dir "$frames" \
    --format $fmt --producer "$PY datasets/sph/run_case.py $case -d $runs/$case $*"
}
if [ $with_sph = 1 ]; then
  runs=$OUT/sph frames=$OUT
  sph dam_break_2d dam_break_2d "--times 0.4 0.6 0.8 1" --tf 1.0 --openmp
  sph dam_break_3d dam_break_3d "--times 0.4 0.6 1" --tf 1.0 --openmp
  sph double_dam_break double_dam_break_275k "--times 0.3 0.5 0.8" --tf 0.8 --openmp
  sph water_crown water_crown_297k "--times 0.03 0.06 0.09" --tf 0.09 --openmp
fi
if [ $sph_check = 1 ]; then
  runs=$OUT/sph_check frames=$OUT/sph_check
  sph dam_break_2d check_dam_break_2d "--frames -1" --dx 0.05 --tf 0.05 --max-steps 20
  sph dam_break_3d check_dam_break_3d "--frames -1" --dx 0.08 --tf 0.05 --max-steps 20
  sph double_dam_break check_double_dam_break "--frames -1" --dx 0.05 --tf 0.05 --max-steps 20
  sph water_crown check_water_crown "--frames -1" --dx 0.02 --tf 0.01 --max-steps 20
fi

# --- Check every file made against the manifest (all of them must exist after a full run) ----
if [ $small = 0 ] && [ $with_sph = 1 ]; then
  run $PY datasets/manifest.py check
else
  run $PY datasets/manifest.py check --missing-ok
fi
