#!/usr/bin/env bash
# End-to-end test of `pvtc decode` and `pvtc quality` (docs/codec.md) on top of generate and encode:
# exit statuses, decode/quality consistency, the CCC effect, JSON. Usage: codec.sh PATH/TO/pvtc
# Needs /usr/bin/python3 (JSON parsing).
set -u
source "$(dirname "$0")/lib.sh" "$@"
require_tools /usr/bin/python3
count_failures
json() { /usr/bin/python3 -c "import json,sys; d=json.load(open('$1')); print($2)"; }

# 7 steps of 21x18x7: x and y not multiples of 4 (padding), T not a multiple of 3 (a padded group)
run 0 generate vortex --size 21x18x7 --steps 7 -o v.nrrd
run 0 generate vortex --size 21x18x7 --steps 6 -o v6.nrrd
run 0 encode v.nrrd -f pvtc -o p.pvtc
run 0 encode v.nrrd -f epvtc -o e.pvtc
run 0 encode v.nrrd -f epvtc --ccc thesis --profile llvmpipe -o et.pvtc
run 0 encode v.nrrd -f raw -o r.pvtc

# quality: one row per real step, a channel summary, sane PSNR, JSON
for f in p e et; do
  run 0 quality $f.pvtc --original v.nrrd --json
  cp out.txt $f.json
  [[ $(json $f.json "len(d['steps'])") == 7 ]] || fail "$f: quality reports $(json $f.json "len(d['steps'])") steps, not 7"
  [[ $(json $f.json "sorted(d['channels'])") == "['B', 'G', 'R']" ]] || fail "$f: channel summary missing"
  [[ $(json $f.json "d['overall']['psnr'] > 25") == True ]] || fail "$f: overall PSNR $(json $f.json "d['overall']['psnr']")"
  [[ $(json $f.json "'psnr_jitter_db' in d['flicker']") == True ]] || fail "$f: no flicker figure"
done
[[ $(json et.json "d['profile'] + ' ' + d['ccc']") == "llvmpipe thesis" ]] || fail "the recorded profile/CCC are not used"
# E-PVTC corrects: better than PVTC, and better than its own colour without the CCC
run 0 quality e.pvtc --original v.nrrd --no-ccc --json
cp out.txt en.json
[[ $(json e.json "d['overall']['psnr'] > $(json p.json "d['overall']['psnr']")") == True ]] || fail "E-PVTC is not above PVTC"
[[ $(json e.json "d['overall']['rmse'] <= $(json en.json "d['overall']['rmse']")") == True ]] ||
  fail "the CCC makes E-PVTC worse"
# raw: lossless, PSNR null in JSON (infinite)
run 0 quality r.pvtc --original v.nrrd --json
[[ $(json out.txt "d['overall']['psnr'] is None and d['overall']['max_abs'] == 0") == True ]] || fail "raw is not lossless"
run 0 quality p.pvtc --original v.nrrd
grep -q "steps in G" out.txt || fail "the text report lacks the channel summary"
grep -q "flicker" out.txt || fail "the text report lacks the flicker figure"

# Several containers at once: the text reports one after another, --json a list of them, --plot one figure.
run 0 quality p.pvtc e.pvtc --original v.nrrd --json --plot fig.png
[[ $(json out.txt "[r['format'] for r in d]") == "['pvtc', 'epvtc']" ]] || fail "two containers: $(head -c 200 out.txt)"
[[ $(json out.txt "d[1]['overall']['psnr']") == $(json e.json "d['overall']['psnr']") ]] || fail "the list's reports differ from one at a time"
/usr/bin/python3 -c "
import sys
from skimage import io
img = io.imread('fig.png')
assert img.shape[0] > 400 and img.shape[1] > 800, img.shape
# the channel colours of the step markers (matplotlib's red, green, blue) are drawn
colours = {tuple(int(c) for c in img[y, x][:3]) for y in range(0, img.shape[0], 2) for x in range(0, img.shape[1], 2)}
for want in ((214, 39, 40), (44, 160, 44), (31, 119, 180)):
    assert want in colours, ('no marker of colour', want)
" || fail "the --plot figure: no PNG of the per-step PSNR"
ls -a | grep -q '\.fig.png.tmp' && fail "--plot left a temporary file"
# --plot without matplotlib's python: exit 5 naming it, nothing written; an unwritable place: exit 4.
PVTC_PYTHON=/nonexistent/python3 "$pvtc" quality p.pvtc --original v.nrrd --plot nofig.png > out.txt 2> err.txt
rc=$?
[[ $rc == 5 ]] || fail "--plot without python: exit $rc, expected 5: $(cat err.txt)"
grep -q "python3-matplotlib" err.txt || fail "--plot without python: $(cat err.txt)"
[[ -e nofig.png ]] && fail "--plot without python wrote nofig.png"
run 4 quality p.pvtc --original v.nrrd --plot nowhere/fig.png

# decode: the decoded NRRD, re-stored losslessly, has exactly the container's error
run 0 decode e.pvtc -o d.nrrd
[[ -s d.nrrd ]] || fail "decode wrote nothing"
run 0 encode d.nrrd -f raw -o d.pvtc
run 0 quality d.pvtc --original v.nrrd --json
[[ $(json out.txt "d['overall']['rmse']") == $(json e.json "d['overall']['rmse']") ]] ||
  fail "decode output differs from what quality measures"
run 0 decode e.pvtc --no-ccc --profile nvidia -o dn.nrrd
grep -q "CCC not applied" out.txt || fail "decode --no-ccc does not say so"

# errors: size mismatch 3, bad file 4, bad option 64; nothing written on failure
run 3 quality p.pvtc --original v6.nrrd
run 4 decode missing.pvtc -o x.nrrd
head -c 100 p.pvtc > cut.pvtc
run 4 decode cut.pvtc -o x.nrrd
run 4 quality cut.pvtc --original v.nrrd
[[ -e x.nrrd ]] && fail "a failed decode left x.nrrd"
run 64 decode p.pvtc --profile foo -o x.nrrd
run 64 quality p.pvtc

finish
echo "codec.sh: all passed"
