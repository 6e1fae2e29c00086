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

# Installed (cmake --install: share/brink/blender/brink_blender beside lib/python3.X/dist-packages): the
# add-on linked from there finds the installed module; copied elsewhere (as Blender's Install from a
# zip does), it finds none until its preferences name the folder.
cmake --install "$build" --prefix "$work/install" --component python > /dev/null
installed=$(ls -d "$work"/install/lib*/python3*/*-packages)
rm "$work/scripts/addons/brink_blender"
ln -s "$work/install/share/brink/blender/brink_blender" "$work/scripts/addons/brink_blender"
mkdir -p "$work/copied/addons"
cp -r "$work/install/share/brink/blender/brink_blender" "$work/copied/addons/"
cat > "$work/installed.py" <<'PY'
import os, sys, addon_utils, bpy
expected, copied = sys.argv[sys.argv.index("--") + 1:]
addon_utils.enable("brink_blender", default_set=True, handle_error=None)
from brink_blender import module_path
support = module_path.support(bpy.context.preferences.addons["brink_blender"].preferences.module_path)
if copied == "copied":
    assert support is None and "preferences" in module_path.error(), module_path.error()
    bpy.context.preferences.addons["brink_blender"].preferences.module_path = expected
    support = module_path.support(expected)
assert support is not None, module_path.error()
assert os.path.realpath(support.__file__).startswith(os.path.realpath(expected)), support.__file__
print("installed checks: all passed")
PY
for layout in linked copied; do
  scripts="$work/scripts"
  [[ $layout == copied ]] && scripts="$work/copied"
  BLENDER_USER_SCRIPTS="$scripts" env -u PYTHONPATH "$blender" -b --factory-startup --python-exit-code 1 \
    --python "$work/installed.py" -- "$installed" "$layout" 2>&1 | tee "$work/log"
  grep -q "installed checks: all passed" "$work/log" || { echo "blender_addon: FAILED (installed, $layout)" >&2; exit 1; }
done
echo "blender_addon: all passed"
