#!/usr/bin/env bash
# The Blender add-on's checks (ctest blender_addon): blender/tests/addon_checks.py in a headless
# Blender with factory settings, the build tree's add-on linked into a scratch user-scripts folder
# (nothing is written to the user's own Blender settings).
# Usage: blender/tests/run_checks.sh BUILD_DIR [BLENDER]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=$(realpath "$1")
blender=${2:-blender}
[[ -f "$build/blender/brink_blender/__init__.py" && -n $(ls "$build"/python/brink/_brink* 2>/dev/null) ]] \
  || { echo "blender_addon: $build has no add-on or module: build _brink first" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/scripts/addons" "$work/config" "$work/out"
ln -s "$build/blender/brink_blender" "$work/scripts/addons/brink_blender"
export BLENDER_USER_SCRIPTS="$work/scripts" BLENDER_USER_CONFIG="$work/config"
export BRINK_SOURCE_DIR=${BRINK_SOURCE_DIR:-$(cd "$here/../.." && pwd)} OMP_WAIT_POLICY=PASSIVE
# No PYTHONPATH: the add-on must find the build's module beside itself.
env -u PYTHONPATH "$blender" -b --factory-startup --python-exit-code 1 \
  --python "$here/addon_checks.py" -- "$work/out" 2>&1 | tee "$work/log"
grep -q "addon checks: all passed" "$work/log" || { echo "blender_addon: FAILED" >&2; exit 1; }
