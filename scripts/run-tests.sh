#!/usr/bin/env bash
# Set-up (packages, configure, build) and then the whole test suite through CTest.
# Extra arguments go to ctest (e.g. -L unit, -R codec).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/setup.sh"
cd "${PVTC_BUILD_DIR:-$root/build}"
ctest --output-on-failure -j "${PVTC_JOBS:-$(nproc)}" "$@"
