#!/usr/bin/env bash
# One frame through the GL slice renderer on llvmpipe and through the CPU reference renderer, same scene,
# byte-identical images required; sweeps of image size, slice count and volume size. For docs/bench-render.md.
# Usage: bench/render.sh [BUILD_DIR] [extra render_bench options, e.g. --sweep-512]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-$root/build}
shift || true
echo "machine: $(nproc) cores, $(lscpu | sed -n 's/^Model name: *//p'), $(free -g | awk '/^Mem:/ {print $2}') GiB;" \
     "$(uname -sr)"
echo "command: $build/bench/render_bench --sweep --json render-bench.json $*"
"$build/bench/render_bench" --sweep --json render-bench.json "$@"
