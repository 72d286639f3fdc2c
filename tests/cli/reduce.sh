#!/usr/bin/env bash
# ctest-labels: gl;softpipe;conformance
# End to end: `pvtc reduce` (docs/reduce.md) shrinks softpipe's known-defect cases to a reproducer folder: the
# default suite's wide raw frame and the full suite's real-size raw frame (vortex 128^3) each to at most 4096
# voxels and 64 pixels, whose repro.c (EGL and OpenGL only) exits 1 on softpipe and 0 on llvmpipe, whose
# suite file runs the reduced case again with the same verdict, and whose commands render it. A case that
# passes is said to, nothing written; bad arguments are usage errors. Usage: reduce.sh PATH/TO/pvtc.
set -u
source "$(dirname "$0")/lib.sh" "$@"
require_tools /usr/bin/python3 make cc
count_failures
py() { /usr/bin/python3 -c "$@"; }

# check_folder DIR: the files, the sizes, and the standalone program's verdict on both drivers.
check_folder() {
  local d=$1 f
  for f in data.nrrd case.pvtc suite.json pixels.txt repro.c Makefile README.md; do
    [[ -s $d/$f ]] || fail "$d has no $f"
  done
  py "
import json
c = json.load(open('$d/suite.json'))['cases'][0]
w, h = c['region'][2:] if 'region' in c else c['image']
assert w * h <= 64, ('pixels', w, h)
" || fail "$d: more than 64 pixels"
  "$pvtc" info "$d/case.pvtc" > info.txt || fail "$d/case.pvtc is not a container"
  py "
import re
m = re.search(r'(\d+)x(\d+)x(\d+)', open('info.txt').read())
x, y, z = map(int, m.groups())
assert x * y * z <= 4096 and x >= 33, (x, y, z)
" || fail "$d: the volume is not reduced: $(head -2 info.txt)"
  (cd "$d" && make > make.txt 2>&1) || fail "$d: make failed: $(cat "$d/make.txt")"
  expect_status 1 env GALLIUM_DRIVER=softpipe "$d/repro"
  grep -q "^FAIL: " out.txt || fail "$d/repro on softpipe: $(cat out.txt)"
  grep -q "renderer: softpipe" out.txt || fail "$d/repro did not run on softpipe: $(head -1 out.txt)"
  expect_status 0 env GALLIUM_DRIVER=llvmpipe "$d/repro"
  grep -q "^PASS: 0 of" out.txt || fail "$d/repro on llvmpipe: $(cat out.txt)"
  grep -q "known defect softpipe-3d-stale-tile\|softpipe-3d-stale-tile" "$d/README.md" || fail "$d/README.md names no defect"
  grep -q "pvtc render case.pvtc --renderer gl --driver softpipe" "$d/README.md" || fail "$d/README.md has no render command"
}

# The default suite's wide raw frame (the main job's), with every file checked.
run 0 reduce --suite default --case frame-raw-wide --driver softpipe -o wide
grep -q "reduced frame-raw-wide to known-defect softpipe-3d-stale-tile at filter" out.txt || fail "reduce: $(cat out.txt)"
grep -q "kept: " err.txt || fail "reduce printed no step it kept"
check_folder wide
# Its suite file: the reduced case again, the same verdict; and its two render commands, the same pixels.
run 2 conform --suite wide/suite.json --driver softpipe
grep -q "KNOWN DEFECT softpipe-3d-stale-tile at filter in reduced" out.txt || fail "the reduced suite: $(cat out.txt)"
(
  cd wide || exit 1
  grep '^pvtc render' README.md | sed "s|^pvtc|$pvtc|" > render.sh
  bash render.sh 2> /dev/null && ! cmp -s driver.png expected.png
) || fail "the README's render commands do not draw the defect"

# The full suite's real-size raw frame: 128^3 at 64x64 with 222 slices, reduced on softpipe.
run 0 reduce --suite full --case frame-real-raw/vortex-128x128x128 --driver softpipe -o real
check_folder real

# From a run's result.json: the case and the driver come from the report.
run 2 conform --driver softpipe --filter frame-raw-wide --report rep
run 0 reduce --result rep/result.json --case frame-raw-wide -o again
grep -q "on gl: softpipe" err.txt || fail "reduce --result did not take the run's driver: $(head -1 err.txt)"
[[ -s again/repro.c ]] || fail "reduce --result wrote no repro.c"

# A case that passes: said so, nothing written. Bad arguments: usage errors naming the problem.
run 1 reduce --suite default --case frame-raw --driver softpipe -o passes
grep -q "nothing to reduce" out.txt || fail "a passing case: $(cat out.txt)"
[[ ! -e passes ]] || fail "a passing case wrote a folder"
run 64 reduce --suite default --case frame-nope --driver softpipe
grep -q "no case named 'frame-nope'" err.txt || fail "an unknown case: $(cat err.txt)"
run 64 reduce --suite default --case probe-trilinear --driver softpipe
grep -q "probe case" err.txt || fail "a probe case: $(cat err.txt)"
run 64 reduce --case frame-raw-wide
grep -q "one of them" err.txt || fail "neither --suite nor --result: $(cat err.txt)"

finish
