#!/usr/bin/env bash
# ctest-labels: gl;softpipe
# End to end: `pvtc trace` reports, for one pixel, the colour `pvtc render --renderer reference` (and so the
# GL path, which equals it on llvmpipe) writes at that pixel, under llvmpipe's row and under softpipe's with
# its defect (whose GL frame it equals too), where it names the taps the defect moved; a pixel outside the viewport is a usage error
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

# softpipe's row (float filter and blend, and its known defect) on a raw volume wider than 32 voxels: the trace
# under --reference-model softpipe gives the pixel softpipe itself draws (its GL frame equals the reference's),
# names the taps the defect moved, and --without-defects gives the defect-free frame's pixel.
"$pvtc" generate head --size 40x32x24 --steps 1 -o "$tmp/h.nrrd" >/dev/null
"$pvtc" encode "$tmp/h.nrrd" -f raw -o "$tmp/h.pvtc" >/dev/null
wide=(--rotate 20 35 10 --size 48x40 --tf ct)
"$pvtc" render "$tmp/h.pvtc" --renderer gl --driver softpipe "${wide[@]}" -o "$tmp/sp_gl.png" 2>/dev/null
"$pvtc" render "$tmp/h.pvtc" --renderer reference --driver softpipe "${wide[@]}" -o "$tmp/sp_ref.png" 2>/dev/null
"$pvtc" render "$tmp/h.pvtc" --renderer reference --driver softpipe --without-defects "${wide[@]}" -o "$tmp/sp_clean.png" 2>/dev/null
cmp -s "$tmp/sp_gl.png" "$tmp/sp_ref.png" || { echo "softpipe's frame differs from its reference model's"; exit 1; }
cmp -s "$tmp/sp_gl.png" "$tmp/sp_clean.png" && { echo "the defect does not show in the wide frame: the test checks nothing"; exit 1; }
/usr/bin/python3 - "$tmp/sp_gl.png" "$tmp/sp_clean.png" > "$tmp/pixels.txt" <<'PY'
import sys
from skimage import io
a, b = io.imread(sys.argv[1]), io.imread(sys.argv[2])
for y in range(a.shape[0]):
    for x in range(a.shape[1]):
        if list(a[y, x]) != list(b[y, x]):
            print(f"{x},{y}")
PY
moved=0
for px in $(head -3 "$tmp/pixels.txt") 10,10; do
  for mode in "with" "without"; do
    extra=(); png=$tmp/sp_gl.png
    [[ $mode == without ]] && { extra=(--without-defects); png=$tmp/sp_clean.png; }
    "$pvtc" trace "$tmp/h.pvtc" --pixel "$px" "${wide[@]}" --reference-model softpipe "${extra[@]}" --json >"$tmp/trace.json"
    /usr/bin/python3 - "$png" "$tmp/trace.json" "$px" <<'PY'
import json, sys
from skimage import io
img, t = io.imread(sys.argv[1]), json.load(open(sys.argv[2]))
x, y = map(int, sys.argv[3].split(','))
if [int(c) for c in img[y, x]] != t["final"] or not t["model"].startswith("softpipe"):
    sys.exit(f"softpipe pixel {x},{y}: trace ({t['model']}) says {t['final']}, the PNG holds {list(img[y, x])}")
PY
    [[ $mode == with ]] && grep -q '"reads"' "$tmp/trace.json" && moved=$((moved + 1))
  done
done
[[ $moved -gt 0 ]] || { echo "no trace of a differing softpipe pixel shows the taps the defect moved"; exit 1; }
"$pvtc" trace "$tmp/h.pvtc" --pixel "$(head -1 "$tmp/pixels.txt")" "${wide[@]}" --driver softpipe >"$tmp/trace.txt"
grep -q "driver model softpipe with defect softpipe-3d-stale-tile" "$tmp/trace.txt" || { echo "the text trace names no model"; exit 1; }
grep -q "defect: tap (32, " "$tmp/trace.txt" || { echo "the text trace shows no moved tap: $(head -5 "$tmp/trace.txt")"; exit 1; }

set +e
"$pvtc" trace "$tmp/v.pvtc" --pixel 48,0 "${view[@]}" >/dev/null 2>&1; rc_out=$?
"$pvtc" trace "$tmp/v.nrrd" --pixel 1,1 "${view[@]}" >/dev/null 2>&1; rc_bad=$?
set -e
[[ $rc_out -eq 64 ]] || { echo "pixel outside the viewport: exit $rc_out, expected 64"; exit 1; }
[[ $rc_bad -eq 4 ]] || { echo "not a container: exit $rc_bad, expected 4"; exit 1; }
echo "trace agrees with the rendered image; bad pixel 64, bad file 4"
