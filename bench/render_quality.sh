#!/usr/bin/env bash
# Image quality of the compressed formats against the ideal renderer (SPEC §8, §9): for each data set,
# float data from `pvtc generate --float`, encoded raw / PVTC / E-PVTC (exact, thesis) at quality fast for
# llvmpipe's decoder, rendered by the reference renderer (= GL on llvmpipe) and by the ideal renderer
# (slices and ray marching) from the float data; PSNR and SSIM from `pvtc compare --json`.
# Usage: bench/render_quality.sh [BUILD_DIR] [SIZE (default 64; "native": each data set's own size, e.g.
# vortex 128³, jet 104×129×129)] [IMAGE (default 256)]; table on stdout.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-$root/build}
n=${2:-64}
img=${3:-256}
pvtc=$build/cli/pvtc
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
view=(--rotate 20 30 0 --size "${img}x${img}" --step 1)
metric() { "$pvtc" compare "$1" "$2" --json | python3 -c 'import json,sys; d=json.load(sys.stdin); print("%.2f dB / %.4f" % (d["psnr"], d["ssim"]))'; }
echo "| data set | ideal | raw | PVTC | E-PVTC exact | E-PVTC thesis |"
echo "|---|---|---|---|---|---|"
for ds in vortex jet; do
  if [ "$n" = native ]; then
    size_opt=()
    label=$("$pvtc" generate --list | awk -v d="$ds" '$1 == d {print $2}')
  else
    size_opt=(--size "${n}x${n}x${n}")
    label="${n}³"
  fi
  "$pvtc" generate "$ds" "${size_opt[@]}" --steps 3 --float -o "$work/$ds.nrrd" >/dev/null 2>&1
  for f in raw pvtc epvtc; do
    "$pvtc" encode "$work/$ds.nrrd" -o "$work/$ds-$f.pvtc" -f $f --quality fast --profile llvmpipe >/dev/null 2>&1
  done
  "$pvtc" encode "$work/$ds.nrrd" -o "$work/$ds-thesis.pvtc" -f epvtc --ccc thesis --quality fast --profile llvmpipe >/dev/null 2>&1
  for f in raw pvtc epvtc thesis; do
    "$pvtc" render "$work/$ds-$f.pvtc" --renderer reference "${view[@]}" -o "$work/$ds-$f.png" 2>/dev/null
  done
  for m in slices march; do
    "$pvtc" render "$work/$ds-raw.pvtc" --renderer ideal --original "$work/$ds.nrrd" --ideal $m "${view[@]}" \
      -o "$work/$ds-ideal-$m.png" 2>/dev/null
    echo "| $ds $label | $m | $(metric "$work/$ds-ideal-$m.png" "$work/$ds-raw.png") |" \
         "$(metric "$work/$ds-ideal-$m.png" "$work/$ds-pvtc.png") |" \
         "$(metric "$work/$ds-ideal-$m.png" "$work/$ds-epvtc.png") |" \
         "$(metric "$work/$ds-ideal-$m.png" "$work/$ds-thesis.png") |"
  done
done
