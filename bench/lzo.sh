#!/usr/bin/env bash
# Runs the stage-1 benchmark on the default data set (the 128³ × 98 vortex) and records the machine, for
# docs/bench-lzo.md. Usage: bench/lzo.sh [BUILD_DIR] [extra lzo_bench options, e.g. --input v.nrrd]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-$root/build}
shift || true
echo "machine: $(nproc) cores, $(lscpu | sed -n 's/^Model name: *//p'), $(free -g | awk '/^Mem:/ {print $2}') GiB;" \
     "$(uname -sr); liblzo2 $(dpkg-query -W -f '${Version}' liblzo2-2 2>/dev/null || echo '?')"
echo "command: $build/bench/lzo_bench --json lzo-bench.json $*"
"$build/bench/lzo_bench" --json lzo-bench.json "$@"
