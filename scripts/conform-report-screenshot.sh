#!/usr/bin/env bash
# The screenshot of docs/conformance.md (docs/images/conform-report.png): the default suite on llvmpipe and on
# softpipe, and on llvmpipe with the reference decoding as Mesa's C decoder does (--reference-profile ideal:
# a real failure, the compressed cases fail at decode), combined by `pvtc report` into one page, rendered by
# headless Chromium (Debian's chromium package; not in scripts/packages.txt, it is needed only here).
# With FAULT=NAME FAULT_LIB=PATH/TO/libpvtc_gl_faults.so the third run is llvmpipe with that seeded fault
# (tests/fault/gl_faults.cpp) instead: docs/images/conform-report-fault.png is FAULT=block-bit.
# Usage: [FAULT=NAME FAULT_LIB=LIB] scripts/conform-report-screenshot.sh PATH/TO/pvtc [OUT.png]
set -euo pipefail
pvtc=$(realpath "${1:?usage: conform-report-screenshot.sh PATH/TO/pvtc [OUT.png]}")
out=$(realpath -m "${2:-$(dirname "$0")/../docs/images/conform-report.png}")
command -v chromium > /dev/null || { echo "chromium is missing (apt-get install chromium)" >&2; exit 1; }
lib=
if [[ -n ${FAULT:-} ]]; then lib=$(realpath "${FAULT_LIB:?FAULT_LIB: the seeded-fault library}"); fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
"$pvtc" conform --driver llvmpipe --report llvmpipe > /dev/null
"$pvtc" conform --driver softpipe --report softpipe > /dev/null
if [[ -n ${FAULT:-} ]]; then
  PVTC_GL_FAULT=$FAULT LD_PRELOAD=$lib "$pvtc" conform --driver llvmpipe --report ideal > /dev/null 2>&1 || [[ $? == 2 ]]
else
  "$pvtc" conform --driver llvmpipe --reference-profile ideal --report ideal > /dev/null || [[ $? == 2 ]]
fi
"$pvtc" report llvmpipe/result.json softpipe/result.json ideal/result.json -o combined > /dev/null
chromium --headless --no-sandbox --disable-gpu --hide-scrollbars --window-size=1400,1000 \
  --screenshot="$work/shot.png" "file://$work/combined/report.html" > /dev/null 2>&1
mkdir -p "$(dirname "$out")"
cp "$work/shot.png" "$out"
echo "$out: $(stat -c %s "$out") bytes"
