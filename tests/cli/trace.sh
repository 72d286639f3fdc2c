#!/usr/bin/env bash
# ctest-labels: gl
# End to end: `pvtc trace` reports, for one pixel, the colour `pvtc render --renderer reference` (and so the
# GL path, which equals it on llvmpipe) writes at that pixel; a pixel outside the viewport is a usage error
# (64) and a file that is not a container a file error (4). Usage: trace.sh PATH/TO/pvtc. Needs /usr/bin/python3
# with scikit-image (scripts/packages.txt) to read the PNG.
set -euo pipefail
pvtc=$(realpath "${1:?usage: trace.sh PATH/TO/pvtc}")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$pvtc" generate vortex --size 24x20x16 --steps 3 -o "$tmp/v.nrrd" >/dev/null
"$pvtc" encode "$tmp/v.nrrd" -f epvtc --quality fast --profile llvmpipe -o "$tmp/v.pvtc" >/dev/null
view=(--step 1 --rotate 15 25 0 --size 48x40)
"$pvtc" render "$tmp/v.pvtc" --renderer reference "${view[@]}" -o "$tmp/ref.png" >/dev/null
lit=0
for px in "20,16" "24,20" "30,12" "2,2"; do
  "$pvtc" trace "$tmp/v.pvtc" --pixel "$px" "${view[@]}" --json >"$tmp/trace.json"
  /usr/bin/python3 - "$tmp/ref.png" "$tmp/trace.json" "$px" <<'PY'
import json, sys
from skimage import io
img = io.imread(sys.argv[1])            # rows from the top, as the PNG is stored; alpha kept as written
t = json.load(open(sys.argv[2]))
x, y = map(int, sys.argv[3].split(','))
png = [int(c) for c in img[y, x]]
if png != t["final"]:
    sys.exit(f"pixel {x},{y}: trace says {t['final']}, the rendered PNG holds {png}")
print(f"pixel {x},{y}: {png} ({len(t['samples'])} samples)")
PY
  grep -q '"final": \[\s*0,\s*0,\s*0,\s*0' "$tmp/trace.json" || lit=$((lit + 1))
done
[[ $lit -gt 0 ]] || { echo "every traced pixel was empty: the test checks nothing"; exit 1; }

set +e
"$pvtc" trace "$tmp/v.pvtc" --pixel 48,0 "${view[@]}" >/dev/null 2>&1; rc_out=$?
"$pvtc" trace "$tmp/v.nrrd" --pixel 1,1 "${view[@]}" >/dev/null 2>&1; rc_bad=$?
set -e
[[ $rc_out -eq 64 ]] || { echo "pixel outside the viewport: exit $rc_out, expected 64"; exit 1; }
[[ $rc_bad -eq 4 ]] || { echo "not a container: exit $rc_bad, expected 4"; exit 1; }
echo "trace agrees with the rendered image; bad pixel 64, bad file 4"
