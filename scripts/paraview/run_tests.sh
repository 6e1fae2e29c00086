#!/usr/bin/env bash
# The ParaView plugin's tests (make paraview-test; CI's own stage): builds the private ParaView
# (sandbox.sh), has the CLI write the reference files, then runs paraview/tests/plugin_checks.py in
# pvbatch, a bad value's message, and the installed plugin from PV_PLUGIN_PATH in pvbatch and in the
# GUI (on a virtual display). Skips (exit 0, saying
# so) only when the ParaView packages cannot be fetched.
# Usage: scripts/paraview/run_tests.sh [BUILD_DIR]   (default build; needs brink_cli and _brink built)
set -euo pipefail
cd "$(dirname "$0")/../.."
build=$(realpath "${1:-build}")
python=/usr/bin/python3
default_prefix=/opt/brink-paraview   # as sandbox.sh chooses it
[[ $(id -u) -eq 0 ]] || default_prefix="${XDG_CACHE_HOME:-$HOME/.cache}/brink-paraview"
prefix=${BRINK_PARAVIEW_PREFIX:-$default_prefix}

code=0
scripts/paraview/sandbox.sh "$prefix" || code=$?
if [[ $code -eq 77 ]]; then
  echo "paraview-test: SKIPPED: the ParaView packages cannot be fetched (see above); nothing was tested"
  exit 0
fi
[[ $code -eq 0 ]] || { echo "paraview-test: the ParaView sandbox failed (exit $code)" >&2; exit "$code"; }
[[ -x "$build/bin/brink" && -f "$build/paraview/brink_paraview.py" ]] \
  || { echo "paraview-test: $build has no brink CLI or plugin: build brink_cli and _brink first" >&2; exit 1; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
brink="$build/bin/brink"
bunny=data/bunny_volume_14k.ply rho=0.30269443325815193
mkdir -p "$work/references/frames"
"$brink" detect "$bunny" -o "$work/references/bunny.vtu" --rho "$rho" -q
"$brink" reconstruct "$bunny" -o "$work/references/bunny_surface.vtp" --rho "$rho" --normals -q
"$brink" reconstruct data/zalesak_turn1.xyz -o "$work/references/zalesak.vtp" --rho 0.01706175593 -q
# Four frames that differ (the bunny scaled, rho kept), with times, and the CLI's flags for each.
PYTHONPATH="$build/python" "$python" - "$bunny" "$work" <<'EOF'
import sys, brink
points, _ = brink.read(sys.argv[1])
entries = []
for k, scale in enumerate((1.0, 1.05, 1.1, 1.15)):
    path = f"{sys.argv[2]}/run_{k:04d}.vtu"
    brink.write(path, points * scale)
    entries.append((0.25 * k, path))
brink.write_collection(f"{sys.argv[2]}/run.pvd", entries)
EOF
"$brink" detect "$work/run.pvd" --output-dir "$work/references/frames" --rho "$rho" -q

export OMP_WAIT_POLICY=PASSIVE
log="$work/pvbatch.log"
PYTHONPATH="$build/python" "$prefix/bin/pvbatch" paraview/tests/plugin_checks.py \
  "$build/paraview/brink_paraview.py" "$work/references" "$work" 2>&1 | tee "$log"
grep -q "plugin checks: all passed" "$log" || { echo "paraview-test: FAILED (plugin_checks.py)" >&2; exit 1; }
# The bad rho of plugin_checks.py: one line naming the filter and brink's words.
grep -q "Boundary Particles: rho: expected a number (the sampling radius, > 0) or 'auto', got '0,3'" "$log" \
  || { echo "paraview-test: FAILED: no message for the bad rho" >&2; exit 1; }

# Installed: cmake --install puts the plugin in share/brink/paraview; from PV_PLUGIN_PATH alone (no
# LoadPlugin, no PYTHONPATH) it finds the module installed beside it.
cmake --install "$build" --prefix "$work/install" --component python > /dev/null
cat > "$work/installed.py" <<'EOF'
import sys
from paraview import simple
import brink
assert brink.__file__.startswith(sys.argv[1]), brink.__file__
print("installed plugin:", simple.BoundaryParticles.__doc__ is not None, brink.__file__)
EOF
env -u PYTHONPATH PV_PLUGIN_PATH="$work/install/share/brink/paraview" \
  "$prefix/bin/pvbatch" "$work/installed.py" "$work/install" 2>&1 | tee "$log"
grep -q "^installed plugin: True" "$log" || { echo "paraview-test: FAILED (installed plugin)" >&2; exit 1; }
# The GUI (paraview, on a virtual display) loads it from PV_PLUGIN_PATH too and runs a filter.
cat > "$work/gui.py" <<EOF
from paraview import simple
import brink
flagged = simple.BoundaryParticles(Input=simple.Sphere(), rho="0.1")
flagged.UpdatePipeline()
points = flagged.GetDataInformation().GetNumberOfPoints()
open("$work/gui.txt", "w").write(f"gui: {points} points, brink from {brink.__file__}\n")
EOF
env -u PYTHONPATH PV_PLUGIN_PATH="$work/install/share/brink/paraview" timeout 300 \
  "$prefix/bin/paraview" --script="$work/gui.py" --exit > "$log" 2>&1 || true
grep -q "^gui: 50 points, brink from $work/install" "$work/gui.txt" 2>/dev/null \
  || { cat "$log" >&2; echo "paraview-test: FAILED (the GUI did not run the plugin)" >&2; exit 1; }
cat "$work/gui.txt"
# The reader matrix's ParaView column (docs/readers.md): every brink output read back by ParaView's
# readers, with the cells the docs mark as read checked.
PYTHONPATH="$build/python" BRINK_CLI="$brink" "$prefix/bin/pvpython" scripts/reader_matrix.py --reader paraview \
  --check-docs || { echo "paraview-test: FAILED (the reader matrix's ParaView column)" >&2; exit 1; }
echo "paraview-test: all passed"
