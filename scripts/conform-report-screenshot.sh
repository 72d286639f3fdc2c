#!/usr/bin/env bash
# The screenshots of docs/conformance.md, written by the report's browser test (tests/browser/report.py):
# docs/images/conform-report-fault.png, the default suite on llvmpipe, on softpipe (against its fails list)
# and on llvmpipe under the seeded fault block-bit, combined by `pvtc report`; and
# docs/images/conform-report.png, the same with the third run on llvmpipe decoding as Mesa's C decoder does
# (--reference-profile ideal: the compressed cases fail at decode). Headless Chromium through Selenium, at
# 1400x1000, after the test's own checks pass.
# Usage: scripts/conform-report-screenshot.sh PATH/TO/pvtc PATH/TO/libpvtc_gl_faults.so [OUT-DIR]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
pvtc=$(realpath "${1:?usage: conform-report-screenshot.sh PATH/TO/pvtc PATH/TO/libpvtc_gl_faults.so [OUT-DIR]}")
faults=$(realpath "${2:?the seeded-fault library (build/tests/fault/libpvtc_gl_faults.so)}")
out=$(realpath -m "${3:-$root/docs/images}")
PVTC_SCREENSHOT_DIR=$out /usr/bin/python3 "$root/tests/browser/report.py" "$pvtc" "$faults" \
  "$root/data/expectations/softpipe-mesa-22.3.txt"
