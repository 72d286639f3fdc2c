#!/usr/bin/env bash
# Runs the codec benchmark (bench/codec_bench.cpp) as recorded in docs/bench-codec.md.
# Usage: bench/codec.sh BUILD_DIR [OUT_DIR]   (BUILD_DIR holds bench/codec_bench)
set -eu
build=${1:?usage: codec.sh BUILD_DIR [OUT_DIR]}
out=${2:-.}
bench=${CODEC_BENCH:-$build/bench/codec_bench}
[[ -x $bench ]] || { echo "no $bench: build the codec_bench target first" >&2; exit 1; }
mkdir -p "$out"
{
  echo "# $(date -u +%FT%TZ) $(uname -m), $(nproc) CPUs: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2)"
  # vortex and jet at half their default size (64^3, 52x64x64), head at a quarter (64^3); one group each
  "$bench" --datasets vortex jet --scale 0.5 --steps 3 --repeat 2 --json "$out/codec-bench-a.json"
  "$bench" --datasets head --scale 0.25 --steps 3 --repeat 2 --json "$out/codec-bench-b.json"
  # the uneven-precision study: 24 steps (8 groups) of 64^3 vortex, 52x64x64 jet; 64^3 head (static)
  "$bench" --precision --datasets vortex jet --scale 0.5 --steps 24
  "$bench" --precision --datasets head --scale 0.25 --steps 12
} 2>&1 | tee "$out/codec-bench.txt"
