#!/usr/bin/env bash
# The checks to run on a machine with a GPU, as one short script (the device tool of a session that is lent
# one; docs/gpu.md, docs/probes.md, docs/bench-player.md say what each result answers). CPU-only machines run
# none of this: every check here needs a GPU driver behind the EGL device platform.
#
#   scripts/gpu-check.sh [PVTC_BINARY] [OUT_DIR]      (DEVICE=N picks the EGL device, default 0)
#
# Writes OUT_DIR/summary.txt and one file per check; exits non-zero only if a command fails unexpectedly.
set -uo pipefail
pvtc=${1:-build/cli/pvtc}
out=${2:-${OUT:-out/gpu-check}}
dev=${DEVICE:-0}
mkdir -p "$out"
log="$out/summary.txt"
: >"$log"
run() {  # run NAME CMD...: keep the output, note the exit status
  local name=$1; shift
  echo "== $name: $*" | tee -a "$log"
  "$@" >"$out/$name.txt" 2>&1
  local rc=$?
  tail -n 15 "$out/$name.txt" | tee -a "$log"
  echo "-- exit $rc" | tee -a "$log"
  return 0
}

run devices "$pvtc" gpuinfo --list
run gpuinfo "$pvtc" gpuinfo --device "$dev"
# Which decode profile the driver matches, and its filtering, layer, blend and fp32 arithmetic.
run probe "$pvtc" probe --device "$dev" --json
cp "$out/probe.txt" "$out/probe.json" 2>/dev/null

# Small data for the VTC comparison, 256³ for the frame rates of SPEC §10.
d="$out/data"; mkdir -p "$d"
"$pvtc" generate vortex --size 128x128x128 --steps 6 -o "$d/v128.nrrd" >/dev/null
"$pvtc" generate vortex --size 256x256x256 --steps 12 -o "$d/v256.nrrd" >/dev/null
for f in pvtc epvtc; do "$pvtc" encode "$d/v128.nrrd" -f $f --quality fast -o "$d/v128-$f.pvtc" >/dev/null; done
for f in raw pvtc epvtc; do "$pvtc" encode "$d/v256.nrrd" -f $f --quality fast -o "$d/v256-$f.pvtc" >/dev/null; done

# VTC 3D textures against the 2D-array path on the same driver (metrics, not bit-exactness: the hardware
# filters z itself in VTC).
for f in pvtc epvtc; do
  run "render-array-$f" "$pvtc" render "$d/v128-$f.pvtc" --device "$dev" --step 1 --size 512x512 -o "$out/$f-array.png"
  run "render-vtc-$f" "$pvtc" render "$d/v128-$f.pvtc" --device "$dev" --step 1 --size 512x512 --texture vtc \
    -o "$out/$f-vtc.png"
  [ -f "$out/$f-vtc.png" ] && run "compare-vtc-$f" "$pvtc" compare "$out/$f-array.png" "$out/$f-vtc.png" --worst 3
  # The driver against the CPU reference on the array path (which profile's arithmetic shows in frames).
  run "render-ref-$f" "$pvtc" render "$d/v128-$f.pvtc" --renderer reference --step 1 --size 512x512 -o "$out/$f-ref.png"
  run "compare-ref-$f" "$pvtc" compare "$out/$f-ref.png" "$out/$f-array.png" --worst 3
done

# Absolute frame rates: 256³ at 512×512, each format, threaded pipeline (SPEC §10; the thesis: 18 fps PVTC,
# 4 fps raw on a 2010 GPU).
for f in raw pvtc epvtc; do
  run "play-$f" "$pvtc" play "$d/v256-$f.pvtc" --window off --device "$dev" --size 512x512 --frames 36 --json "$out/play-$f.json"
done
echo "results in $out" | tee -a "$log"
