#!/usr/bin/env bash
# Peak memory and time of the commands that read an animation (docs/bench-memory.md): pvtc encode (pvtc,
# epvtc, raw), import, quality and decode on the vortex at 128^3 and 256^3 with 12 and 98 steps (8-bit
# NRRD), and encode of a 512^3 x 24 float32 raw file (12.9 GB). Peak RSS from GNU time's %M; each command
# once (memory does not vary run to run; the times are single runs on a shared machine).
# Usage: bench/memory.sh BUILD_DIR [OUT_DIR [BEFORE_BUILD_DIR]]
#   BEFORE_BUILD_DIR: a build of an earlier commit, measured on the same inputs in the same run (its
#   512^3 float encode is left out when it would need more memory than the machine has).
# Environment: SIZES (default "128 256"), STEPS (default "12 98"), BIG=0 to skip the 512^3 input.
set -euo pipefail
build=${1:?usage: bench/memory.sh BUILD_DIR [OUT_DIR [BEFORE_BUILD_DIR]]}
out=${2:-/tmp/pvtc-memory}
before=${3:-}
mkdir -p "$out"
data="$out/data"
mkdir -p "$data"
source "$(dirname "$0")/memory_lib.sh"

builds=("after:$build/cli/pvtc")
[[ -n $before ]] && builds+=("before:$before/cli/pvtc")
gen="$build/cli/pvtc"
{
  echo "# $(date -u +%FT%TZ) $(uname -m), $(nproc) CPUs, $(free -g | awk '/Mem:/ {print $2}') GiB;" \
    "load $(cut -d' ' -f1-3 /proc/loadavg)"
  echo
  echo "| build | command | input | peak RSS (MB) | time (s) |"
  echo "|---|---|---|---|---|"
  for size in ${SIZES:-128 256}; do
    for steps in ${STEPS:-12 98}; do
      in="$data/vortex-${size}-${steps}.nrrd"
      [[ -f $in ]] || "$gen" generate vortex --size "${size}x${size}x${size}" --steps "$steps" -o "$in" >/dev/null
      name="${size}^3 x ${steps}"
      for b in "${builds[@]}"; do
        label=${b%%:*} pvtc=${b#*:}
        for f in pvtc epvtc raw; do
          measure "$label" "encode -f $f" "$name" "$pvtc" encode "$in" -f "$f" -o "$out/$label-$f.pvtc"
        done
        measure "$label" "import" "$name" "$pvtc" import "$in" -o "$out/$label-import.nrrd"
        measure "$label" "quality" "$name" "$pvtc" quality "$out/$label-pvtc.pvtc" --original "$in"
        measure "$label" "decode" "$name" "$pvtc" decode "$out/$label-pvtc.pvtc" -o "$out/$label-decode.nrrd"
      done
      [[ -n $before ]] && for f in pvtc epvtc raw; do
        cmp -s "$out/after-$f.pvtc" "$out/before-$f.pvtc" || echo "DIFFERENT BYTES: $f $name" >&2
      done
      rm -f "$out"/*.pvtc "$out"/*.nrrd
    done
  done
  if [[ ${BIG:-1} != 0 ]]; then
    big="$data/float-512-24.raw"
    [[ -f $big ]] || /usr/bin/python3 - "$big" <<'EOF'
# 24 steps of a moving smooth field, float32, x fastest: written a step at a time (numpy).
import sys
import numpy as np
n, steps = 512, 24
z, y, x = np.meshgrid(*(np.linspace(-1, 1, n, dtype=np.float32),) * 3, indexing="ij")
with open(sys.argv[1], "wb") as f:
    for t in range(steps):
        phase = np.float32(t * 0.2)
        v = np.sin(4 * x + phase) * np.cos(3 * y - phase) + np.float32(0.5) * np.sin(5 * z + 2 * phase)
        f.write(np.ascontiguousarray(v, dtype=np.float32).tobytes())
EOF
    for f in pvtc; do
      measure after "encode -f $f" "512^3 x 24 float32 raw" "$build/cli/pvtc" encode "$big" --raw-extent 512x512x512 \
        --raw-type float32 --raw-steps 24 -f "$f" -o "$out/big.pvtc"
      measure after "encode -f $f --range -1.5:1.5" "512^3 x 24 float32 raw" "$build/cli/pvtc" encode "$big" \
        --raw-extent 512x512x512 --raw-type float32 --raw-steps 24 --range -1.5:1.5 -f "$f" -o "$out/big.pvtc"
    done
    rm -f "$out/big.pvtc"
  fi
  echo
  echo "# end $(date -u +%FT%TZ); load $(cut -d' ' -f1-3 /proc/loadavg)"
} 2>&1 | tee "$out/memory.md"
