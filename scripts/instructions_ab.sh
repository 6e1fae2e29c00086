#!/usr/bin/env bash
# A/B of two brink binaries by the instructions they execute (valgrind's I refs, one thread) on the
# bundled frames' reconstruct and detect, and whether their outputs are the same bytes. Unlike a
# timing, the count does not move with the machine's load, so a refactor can be checked against the
# 3 % rule on a shared machine. Prints figures; asserts nothing. About 2 minutes. (Its profile goes to
# the scratch folder, never to a device path: as root a write there can replace the device.)
#
#   scripts/instructions_ab.sh OLD_BRINK NEW_BRINK
set -euo pipefail
cd "$(dirname "$0")/.."
old=${1:?usage: scripts/instructions_ab.sh OLD_BRINK NEW_BRINK}
new=${2:?usage: scripts/instructions_ab.sh OLD_BRINK NEW_BRINK}
command -v valgrind >/dev/null || { echo "instructions_ab.sh: needs valgrind (apt-get install valgrind)" >&2; exit 1; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
# One OpenMP thread: Eigen parallelises the RBF solve on its own, and waiting threads count instructions.
export OMP_WAIT_POLICY=passive OMP_NUM_THREADS=1

# name | subcommand and arguments (the output file's extension last)
cases=(
  "2D zalesak apss|reconstruct data/zalesak_turn1.xyz --rho 0.01706175593|svg"
  "2D zalesak rbf|reconstruct data/zalesak_turn1.xyz --rho 0.01706175593 --curve-field rbf|vtp"
  "2D vortex apss|reconstruct data/sandim_vortex_frame100.dat --rho 0.022105|svg"
  "2D dam break apss|reconstruct data/dam_break_2d_t0.4.xyz --rho 0.038973316441317865|vtk"
  "3D bunny apss|reconstruct data/bunny_volume_14k.ply --rho 0.30269443325815193|ply"
  "3D bunny colorfield|reconstruct data/bunny_volume_14k.ply --rho 0.30269443325815193 --surface colorfield|ply"
  "3D bunny detect|detect data/bunny_volume_14k.ply --rho 0.30269443325815193|txt"
)
instructions() {  # binary output arguments...
  local bin=$1 file=$2
  shift 2
  # shellcheck disable=SC2068
  valgrind --tool=cachegrind --cache-sim=no --cachegrind-out-file="$out/cachegrind.out" "$bin" $@ --threads 1 -o "$file" \
    2>&1 >/dev/null | grep -oP 'I\s+refs:\s+\K[\d,]+' | tr -d ,
}
printf '%-22s %15s %15s %8s  %s\n' case old new change outputs
for c in "${cases[@]}"; do
  IFS='|' read -r name args ext <<<"$c"
  a=$(instructions "$old" "$out/old.$ext" $args)
  b=$(instructions "$new" "$out/new.$ext" $args)
  same=$(cmp -s "$out/old.$ext" "$out/new.$ext" && echo same || echo DIFFERENT)
  printf '%-22s %15s %15s %+7.2f%%  %s\n' "$name" "$a" "$b" "$(awk -v a="$a" -v b="$b" 'BEGIN { print 100 * (b - a) / a }')" "$same"
done
