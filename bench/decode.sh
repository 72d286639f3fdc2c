#!/usr/bin/env bash
# Decode benchmark (docs/bench-codec.md, "Decode speed"): bench/decode_bench.cpp on the vortex data set, one
# group at 128^3 (6 MiB decoded, what one player step decodes) and at 256^3 (48 MiB, past the caches).
# Usage: bench/decode.sh BUILD_DIR [OUT_DIR]
set -euo pipefail
build=${1:?usage: bench/decode.sh BUILD_DIR [OUT_DIR]}
out=${2:-.}
bench=${DECODE_BENCH:-$build/bench/decode_bench}
[[ -x $bench ]] || { echo "no $bench: build the decode_bench target first" >&2; exit 1; }
mkdir -p "$out"
{
  echo "# $(date -u +%FT%TZ) $(uname -m), $(nproc) CPUs: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2); load $(cut -d' ' -f1-3 /proc/loadavg)"
  "$bench" --dataset vortex --scale 1 --repeat 5 --json "$out/decode-bench-128.json"
  "$bench" --dataset vortex --scale 2 --repeat 3 --all-profiles false --json "$out/decode-bench-256.json"
  echo "# end $(date -u +%FT%TZ); load $(cut -d' ' -f1-3 /proc/loadavg)"
} 2>&1 | tee "$out/decode-bench.txt"
