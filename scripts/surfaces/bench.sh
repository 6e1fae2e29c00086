#!/usr/bin/env bash
# Surface benchmark for `make bench`: detect -> normals -> surface (the band's APSS, the default, and
# Screened Poisson) -> cleanup on the bundled 14K bunny, and, when datasets/make_datasets.sh made them,
# on the 114K bunny against the npm bunny's mesh and on the two smooth bunnies against their own
# surfaces. Medians of 3 runs, OpenMP's passive wait policy (the machine may be shared). Prints
# figures; asserts nothing.
set -euo pipefail
cd "$(dirname "$0")/../.."
bench=${1:-build/bin/surface_bench}
export OMP_WAIT_POLICY=passive
for surface in apss poisson; do
  "$bench" data/bunny_volume_14k.ply 0.30269443325815193 --repeat 3 --surface $surface
done
# Sets file and rho to the manifest's row for the dataset named $1.
manifest_row() {
  local row
  row=$(awk -F'\t' -v n="$1" '$1 == n {print $2 "\t" $4}' datasets/manifest.tsv)
  file=${row%%$'\t'*}
  rho=${row##*$'\t'}
}
manifest_row bunny_114k
js=datasets/generated/npm/node_modules/bunny/index.js
if [[ -f "$file" && -f "$js" ]]; then
  mkdir -p build/surfaces
  /usr/bin/python3 scripts/surfaces/reference_mesh.py "$js" build/surfaces/bunny_reference.obj > /dev/null
  for surface in apss poisson; do
    "$bench" "$file" "$rho" --reference build/surfaces/bunny_reference.obj --repeat 3 --surface $surface
  done
else
  echo "skipping bunny_114k (run make datasets)"
fi
# The bunnies without the npm mesh's creases, each against its own subdivided surface (docs/surfaces.md,
# "A bunny without creases"): where the max measures the surface rather than the data.
for name in bunny_smooth_100k bunny_smooth_113k; do
  manifest_row "$name"
  if [[ -f "$file" && -f "${file%.ply}_surface.obj" ]]; then
    "$bench" "$file" "$rho" --reference "${file%.ply}_surface.obj" --repeat 3 --surface apss
  else
    echo "skipping $name (run make datasets)"
  fi
done
