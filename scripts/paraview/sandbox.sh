#!/usr/bin/env bash
# A private ParaView (Debian's 5.11) that does not touch python3-vtk9: python3-paraview Conflicts with
# python3-vtk9, which brink's own tests need, so it is never installed with apt. Instead its
# dependencies are installed (only those missing, none of which conflicts), the two packages are
# downloaded and unpacked with dpkg -x into PREFIX, and PREFIX/bin gets pvpython and pvbatch wrappers
# (and paraview, the GUI) that point PYTHONPATH and LD_LIBRARY_PATH there and run under xvfb-run when
# there is no display.
# Usage: scripts/paraview/sandbox.sh [PREFIX]   (default: $BRINK_PARAVIEW_PREFIX, else
# /opt/brink-paraview as root and ~/.cache/brink-paraview otherwise)
# Exit codes: 0 ready (also when it already was), 77 the packages cannot be fetched (no network, no
# apt source: the tests skip), 1 anything else.
set -euo pipefail
default_prefix=/opt/brink-paraview
[[ $(id -u) -eq 0 ]] || default_prefix="${XDG_CACHE_HOME:-$HOME/.cache}/brink-paraview"
prefix=${1:-${BRINK_PARAVIEW_PREFIX:-$default_prefix}}
# The stamp names this script's revision too: a prefix an older one made is made again.
stamp="$prefix/.brink-sandbox-5.11-r3"
[[ -f "$stamp" && -x "$prefix/bin/pvbatch" ]] && exit 0

# What `apt-cache depends paraview python3-paraview` lists (Debian 12), plus xvfb and xauth for
# xvfb-run. The twisted/autobahn pair is paraview.web's; kept so the unpacked tree is complete.
deps=(
  tcl libavcodec59 libavformat59 libavutil57 libdouble-conversion3 libexpat1 libfreetype6 libgdal32
  libgl2ps1.4 libglew2.2 libglx0 libhdf5-openmpi-103-1 libjpeg62-turbo liblz4-1 liblzma5 libnetcdf19
  libogg0 libopengl0 libopenmpi3 libpng16-16 libpython3.11 libqt5core5a libqt5gui5 libqt5help5
  libqt5network5 libqt5opengl5 libqt5widgets5 libswscale6 libtheora0 libtiff6 libx11-6 libxcursor1
  libxml2 zlib1g python3-matplotlib python3-autobahn python3-mpi4py python3-six python3-twisted
  xvfb xauth
)
sudo=""
if [[ $(id -u) -ne 0 ]]; then
  command -v sudo >/dev/null || { echo "paraview sandbox: need root (or sudo) for apt-get" >&2; exit 1; }
  sudo="sudo"
fi
export DEBIAN_FRONTEND=noninteractive
missing=()
for p in "${deps[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done
if [[ ${#missing[@]} -gt 0 ]]; then
  echo "paraview sandbox: installing ${missing[*]}" >&2
  # Refuse anything that would remove a package (python3-vtk9 above all).
  if $sudo apt-get install -s --no-install-recommends "${missing[@]}" 2>/dev/null | grep -q '^Remv'; then
    echo "paraview sandbox: installing ${missing[*]} would remove packages; not done" >&2
    exit 1
  fi
  if ! $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2; then
    $sudo apt-get update -qq >&2 || { echo "paraview sandbox: apt-get update failed: cannot fetch packages" >&2; exit 77; }
    $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2 \
      || { echo "paraview sandbox: cannot fetch ${missing[*]}" >&2; exit 77; }
  fi
fi

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
if ! (cd "$work" && apt-get download -qq paraview python3-paraview >&2); then
  $sudo apt-get update -qq >&2 || true
  (cd "$work" && apt-get download -qq paraview python3-paraview >&2) \
    || { echo "paraview sandbox: cannot download paraview, python3-paraview" >&2; exit 77; }
fi
rm -rf "$prefix.new"
mkdir -p "$prefix.new/bin"
for deb in "$work"/*.deb; do dpkg -x "$deb" "$prefix.new"; done
# Debian's 5.11 imports inspect.getargspec, which Python 3.11 removed, so no Python plugin loads
# ("Failed to import paraview.detail.pythonalgorithm"); getfullargspec has the same .args.
algorithm="$prefix.new/usr/lib/python3/dist-packages/paraview/detail/pythonalgorithm.py"
sed -i 's/^from inspect import getargspec$/from inspect import getfullargspec as getargspec/' "$algorithm"
grep -q 'getfullargspec as getargspec' "$algorithm" \
  || { echo "paraview sandbox: $algorithm: the getargspec line to fix is not there" >&2; exit 1; }

# The wrappers: the unpacked tree's Python packages before the system's (its vtkmodules shadows
# python3-vtk9's), its libraries before the system's, and a virtual display when none is set.
for tool in pvpython pvbatch paraview; do
  cat > "$prefix.new/bin/$tool" <<WRAP
#!/usr/bin/env bash
root="\$(cd "\$(dirname "\$0")/.." && pwd)"
export PYTHONPATH="\$root/usr/lib/python3/dist-packages\${PYTHONPATH:+:\$PYTHONPATH}"
export LD_LIBRARY_PATH="\$root/usr/lib/x86_64-linux-gnu\${LD_LIBRARY_PATH:+:\$LD_LIBRARY_PATH}"
export OMP_WAIT_POLICY=\${OMP_WAIT_POLICY:-PASSIVE}
if [[ -z "\${DISPLAY:-}" ]]; then
  exec xvfb-run -a -s "-screen 0 1280x1024x24" "\$root/usr/bin/$tool" "\$@"
fi
exec "\$root/usr/bin/$tool" "\$@"
WRAP
  chmod +x "$prefix.new/bin/$tool"
done
touch "$prefix.new/.brink-sandbox-5.11-r3"
rm -rf "$prefix"
mv "$prefix.new" "$prefix"
echo "paraview sandbox: $prefix/bin/pvpython, $prefix/bin/pvbatch, $prefix/bin/paraview" >&2
