#!/usr/bin/env bash
# Encoding throughput, 1 thread against 2 (docs/bench-throughput.md): pvtc encode -f raw, pvtc and epvtc of
# the vortex at 128^3 and 256^3 with 98 steps (8-bit NRRD), in MB/s of input (the NRRD's voxel bytes over
# the wall time, range pass included). The thread count is the process's CPU affinity (taskset -c 0, or
# 0,1): oneTBB sizes its thread pool to the CPUs the process may run on, and pvtc has no thread option of its
# own. Each run's wall time from GNU time; RUNS runs each (default 1), the median kept.
# Usage: bench/throughput.sh BUILD_DIR [OUT_DIR]
# Environment: SIZES (default "128 256"), STEPS (default 98), FORMATS (default "raw pvtc epvtc"), RUNS.
set -euo pipefail
build=${1:?usage: bench/throughput.sh BUILD_DIR [OUT_DIR]}
out=${2:-/tmp/pvtc-throughput}
pvtc="$build/cli/pvtc"
mkdir -p "$out/data"
[[ -x /usr/bin/time ]] || { echo "needs GNU time (/usr/bin/time, Debian package time)" >&2; exit 1; }
command -v taskset > /dev/null || { echo "needs taskset (Debian package util-linux)" >&2; exit 1; }
(($(nproc) >= 2)) || { echo "needs 2 CPUs" >&2; exit 1; }

# The median wall seconds of RUNS runs of the command.
wall() {
  local runs=() i
  for ((i = 0; i < ${RUNS:-1}; i++)); do
    /usr/bin/time -o "$out/time.txt" -f '%e' "$@" > /dev/null 2> "$out/stderr.txt" ||
      { echo "FAILED: $* : $(tail -3 "$out/stderr.txt")" >&2; return 1; }
    runs+=("$(tail -1 "$out/time.txt")")
  done
  printf '%s\n' "${runs[@]}" | sort -g | awk '{v[NR] = $1} END {print v[int((NR + 1) / 2)]}'
}

{
  echo "# $(date -u +%FT%TZ) $(uname -m), $(nproc) CPUs; load $(cut -d' ' -f1-3 /proc/loadavg); runs ${RUNS:-1}"
  echo
  echo "| input | format | 1 thread (s) | MB/s | 2 threads (s) | MB/s | speed-up |"
  echo "|---|---|---|---|---|---|---|"
  for size in ${SIZES:-128 256}; do
    steps=${STEPS:-98}
    in="$out/data/vortex-${size}-${steps}.nrrd"
    [[ -f $in ]] || "$pvtc" generate vortex --size "${size}x${size}x${size}" --steps "$steps" -o "$in" > /dev/null
    mb=$(awk -v n="$size" -v t="$steps" 'BEGIN {print n * n * n * t / 1e6}')
    for f in ${FORMATS:-raw pvtc epvtc}; do
      one=$(wall taskset -c 0 "$pvtc" encode "$in" -f "$f" -o "$out/one.pvtc")
      two=$(wall taskset -c 0,1 "$pvtc" encode "$in" -f "$f" -o "$out/two.pvtc")
      cmp -s "$out/one.pvtc" "$out/two.pvtc" || echo "DIFFERENT BYTES: $f ${size}^3 with 1 and 2 threads" >&2
      awk -v i="${size}^3 x $steps" -v f="$f" -v mb="$mb" -v a="$one" -v b="$two" \
        'BEGIN {printf "| %s | %s | %.2f | %.0f | %.2f | %.0f | %.2fx |\n", i, f, a, mb / a, b, mb / b, a / b}'
      rm -f "$out/one.pvtc" "$out/two.pvtc"
    done
  done
  echo
  echo "# end $(date -u +%FT%TZ); load $(cut -d' ' -f1-3 /proc/loadavg)"
} 2>&1 | tee "$out/throughput.md"
