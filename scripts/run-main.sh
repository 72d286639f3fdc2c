#!/usr/bin/env bash
# Set-up (packages, configure, build) and then the main job on the built-in data:
#  1. the default conformance suite on this machine's OpenGL driver (llvmpipe everywhere) and on Mesa's
#     softpipe: driver probes that identify the driver model, and frames rendered by the GL path and the CPU
#     reference under that model, compared, reported (JSON, JUnit XML, HTML); softpipe's known defect
#     (softpipe-3d-stale-tile, a raw frame wider than 32 voxels) checked against its fails list, then reduced
#     to a reproducer (a standalone EGL/GL program that fails on softpipe and passes on llvmpipe);
#  2. the codec chain on the vortex data set: generate -> encode raw+LZO, PVTC, E-PVTC and ASTC (5x5 blocks
#     with 4 steps per group, 4x4 with 3; issue 26) -> verify every checksum -> per-step quality against the
#     original, the formats side by side -> one frame rendered through GL and the reference, compared bit for
#     bit.
# Output goes to out/main (PVTC_OUT to change); PVTC_MAIN_SIZE / PVTC_MAIN_STEPS set the vortex's size.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/setup.sh"
pvtc="${PVTC_BUILD_DIR:-$root/build}/cli/pvtc"
out=${PVTC_OUT:-$root/out/main}
size=${PVTC_MAIN_SIZE:-128x128x128}
steps=${PVTC_MAIN_STEPS:-98}
mkdir -p "$out"

step() { printf '\n== %s\n' "$*"; }
step "conformance suite 'default' on $("$pvtc" gpuinfo 2>/dev/null | grep -i -m1 renderer || echo 'the default EGL device')"
"$pvtc" conform --suite default --report "$out/conformance"
step "conformance suite 'default' on softpipe (Mesa's second software driver, OpenGL 3.3), against its fails list"
"$pvtc" conform --suite default --driver softpipe --expect "$root/data/expectations/softpipe-mesa-22.3.txt" \
  --report "$out/conformance-softpipe"
step "softpipe's known defect reduced to a reproducer (docs/reduce.md)"
"$pvtc" reduce --suite default --case frame-raw-wide --driver softpipe -o "$out/reduce-frame-raw-wide"
make -s -C "$out/reduce-frame-raw-wide"
set +e
GALLIUM_DRIVER=softpipe "$out/reduce-frame-raw-wide/repro"; on_softpipe=$?
GALLIUM_DRIVER=llvmpipe "$out/reduce-frame-raw-wide/repro" | tail -1; on_llvmpipe=$?
set -e
echo "repro.c: exit $on_softpipe on softpipe, $on_llvmpipe on llvmpipe"
[[ $on_softpipe == 1 && $on_llvmpipe == 0 ]]

step "generate vortex ${size} x ${steps} steps"
"$pvtc" generate vortex --size "$size" --steps "$steps" -o "$out/vortex.nrrd"
# name, then pvtc encode's options
encodes=("raw -f raw --lzo fast" "pvtc -f pvtc --lzo none" "epvtc -f epvtc --lzo none"
         "astc-5x5-4 -f astc --footprint 5x5 --group-steps 4" "astc-4x4-3 -f astc --footprint 4x4 --group-steps 3")
for spec in "${encodes[@]}"; do
  set -- $spec
  name=$1; shift
  step "encode $*"
  "$pvtc" encode "$out/vortex.nrrd" "$@" -o "$out/vortex-$name.pvtc"
  "$pvtc" verify "$out/vortex-$name.pvtc"
  "$pvtc" info "$out/vortex-$name.pvtc" >"$out/info-$name.txt"
  sed -n 1,14p "$out/info-$name.txt"   # the header and the first groups; the whole index is in the file
done
for f in pvtc epvtc astc-5x5-4 astc-4x4-3; do
  step "quality of $f against the original"
  "$pvtc" quality "$out/vortex-$f.pvtc" --original "$out/vortex.nrrd" | tee "$out/quality-$f.txt" | tail -n 12
  "$pvtc" quality "$out/vortex-$f.pvtc" --original "$out/vortex.nrrd" --json >"$out/quality-$f.json"
done
step "the formats side by side (bits per voxel per step: payload bits over X*Y*Z*T)"
printf '%-12s %-15s %10s %12s %12s\n' file format bits/vox/st "PSNR dB" "jitter dB"
for f in pvtc epvtc astc-5x5-4 astc-4x4-3; do
  bits=$("$pvtc" info "$out/vortex-$f.pvtc" --json | python3 -c "
import json, sys
t = json.load(sys.stdin)['totals']
print(f\"{8 * t['decoded_bytes'] / t['voxel_bytes']:.3f}\")")
  python3 -c "
import json
q = json.load(open('$out/quality-$f.json'))
print(f\"{'$f':<12} {q['format']:<15} {'$bits':>10} {q['overall']['psnr']:12.3f} {q['flicker']['psnr_jitter_db']:12.3f}\")"
done | tee "$out/quality-summary.txt"
step "per-step quality of PVTC and E-PVTC as a picture"
"$pvtc" quality "$out/vortex-pvtc.pvtc" "$out/vortex-epvtc.pvtc" --original "$out/vortex.nrrd" \
  --plot "$out/quality.png" > /dev/null

step "render step 1 of the E-PVTC file through OpenGL and the CPU reference, and compare"
view=(--step 1 --rotate 20 30 0 --size 512x512)
"$pvtc" render "$out/vortex-epvtc.pvtc" --renderer gl "${view[@]}" -o "$out/frame-gl.png"
"$pvtc" render "$out/vortex-epvtc.pvtc" --renderer reference "${view[@]}" -o "$out/frame-reference.png"
"$pvtc" compare "$out/frame-gl.png" "$out/frame-reference.png" --diff "$out/frame-diff.png"

step "done"
echo "conformance report: $out/conformance/report.html (softpipe: $out/conformance-softpipe/report.html)"
echo "reproducer:         $out/reduce-frame-raw-wide/README.md"
echo "quality figure:     $out/quality.png"
echo "all outputs:        $out"
