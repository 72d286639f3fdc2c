#!/usr/bin/env bash
# Set-up (packages, configure, build) and then the main job on the built-in data.
# Until the conformance suite lands (issue 6), the main job is the longest end-to-end chain that works:
#   generate the vortex data set -> encode raw+LZO, PVTC and E-PVTC -> verify every checksum -> quality report.
# Output goes to out/main (PVTC_OUT to change); set PVTC_MAIN_SIZE / PVTC_MAIN_STEPS for other sizes.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/setup.sh"
pvtc="${PVTC_BUILD_DIR:-$root/build}/cli/pvtc"
out=${PVTC_OUT:-$root/out/main}
size=${PVTC_MAIN_SIZE:-128x128x128}
steps=${PVTC_MAIN_STEPS:-98}
mkdir -p "$out"

step() { printf '\n== %s\n' "$*"; }
step "generate vortex ${size} x ${steps} steps"
"$pvtc" generate vortex --size "$size" --steps "$steps" -o "$out/vortex.nrrd"
for spec in "raw fast" "pvtc none" "epvtc none"; do
  set -- $spec
  step "encode -f $1 --lzo $2"
  "$pvtc" encode "$out/vortex.nrrd" -f "$1" --lzo "$2" -o "$out/vortex-$1.pvtc"
  "$pvtc" verify "$out/vortex-$1.pvtc"
  "$pvtc" info "$out/vortex-$1.pvtc" | head -n 20
done
for f in pvtc epvtc; do
  step "quality of $f against the original"
  "$pvtc" quality "$out/vortex-$f.pvtc" --original "$out/vortex.nrrd" | tee "$out/quality-$f.txt" | tail -n 12
done
step "done: outputs in $out"
