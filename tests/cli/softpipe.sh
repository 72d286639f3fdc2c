#!/usr/bin/env bash
# ctest-labels: gl;softpipe;conformance
# End to end on the second driver (SPEC §11): the GL path runs on softpipe's OpenGL 3.3 core context; the
# probes name each stage's model and the row (softpipe: ideal decode, float32 filtering; llvmpipe: llvmpipe,
# fixed8); the default suite is bit-exact on both drivers under the identified model, and fails at the
# decode stage when the other driver's model is forced; `pvtc render` through GL and through the reference
# with the softpipe model writes the same PNG for raw, PVTC and E-PVTC (both CCC formulas, both layer
# modes) on odd sizes and oblique views; the baseline GL path (no optional features) renders llvmpipe's
# bytes; unknown drivers and a driver below 3.3 are exit 5 naming what there is.
# Usage: softpipe.sh PATH/TO/pvtc
set -uo pipefail
source "$(dirname "$0")/lib.sh" "$@"
count_failures
require_tools python3

json_field() { python3 -c "import json,sys; d=json.load(open('$1')); print(eval('d' + sys.argv[1]))" "$2"; }

run 0 gpuinfo --driver softpipe
grep -q "renderer: *softpipe" out.txt || fail "gpuinfo --driver softpipe: $(head -3 out.txt)"
grep -q "GL path: *OpenGL 3.3 core" out.txt || fail "softpipe's GL path is not 3.3: $(grep 'GL path' out.txt)"

# softpipe's probes fail the filter stage (its known defect); llvmpipe's pass.
run 2 probe --driver softpipe --json --samples 2048
mv out.txt probe_softpipe.json
run 0 probe --driver llvmpipe --json --samples 2048
mv out.txt probe_llvmpipe.json
[[ $(json_field probe_softpipe.json '["stages"]["decode"]') == ideal ]] || fail "softpipe decode: $(json_field probe_softpipe.json '["stages"]')"
[[ $(json_field probe_softpipe.json '["stages"]["filter"]') == float32 ]] || fail "softpipe filter"
[[ $(json_field probe_softpipe.json '["stages"]["blend"]') == float32 ]] || fail "softpipe blend"
[[ $(json_field probe_softpipe.json '["stages"]["layer"]') == half-up ]] || fail "softpipe layer"
[[ $(json_field probe_softpipe.json '["driver_model"]') == softpipe ]] || fail "softpipe row: $(json_field probe_softpipe.json '["identification"]')"
[[ $(json_field probe_softpipe.json '["defects"][0]["name"]') == softpipe-3d-stale-tile ]] || fail "softpipe's defect is not named: $(json_field probe_softpipe.json '["identification"]')"
[[ $(json_field probe_softpipe.json '["stages_with_defects"]["filter"][0]["model"]') == float32 ]] || fail "softpipe's filter stage"
[[ $(json_field probe_llvmpipe.json '["defects"]') == "[]" ]] || fail "llvmpipe has no known defect: $(json_field probe_llvmpipe.json '["defects"]')"
# In text: the filter stage fails and says where (texture, taps, both values, how many samples).
run 2 probe --driver softpipe --probe trilinear --samples 4096
grep -q "FAILURE (float32 with known defect softpipe-3d-stale-tile: a known defect)" out.txt || fail "the trilinear probe on softpipe: $(tail -5 out.txt)"
grep -Eq "r8 129x9x5 linear clamp_to_edge vs float32 model +4096 samples, +[1-9][0-9]* mismatches" out.txt || fail "no mismatch count for the wide shape: $(grep 129x9x5 out.txt)"
grep -A1 "r8 129x9x5 linear clamp_to_edge vs float32 model  " out.txt | grep -Eq "worst: \(s, t, r\) = .*, taps x (31-32|63-64|95-96|127-128), y .*: driver \([0-9]+, 0, 0, 255\), model \(" ||
  fail "the worst sample names no tile edge, taps or values: $(grep -A1 '129x9x5 linear clamp_to_edge vs float32 model  ' out.txt)"
grep -q "filter: *float32 with known defect softpipe-3d-stale-tile" out.txt || fail "the stage line: $(grep '^filter:' out.txt)"
[[ $(json_field probe_llvmpipe.json '["stages"]["decode"]') == llvmpipe ]] || fail "llvmpipe decode"
[[ $(json_field probe_llvmpipe.json '["stages"]["filter"]') == fixed8 ]] || fail "llvmpipe filter"
[[ $(json_field probe_llvmpipe.json '["driver_model"]') == llvmpipe ]] || fail "llvmpipe row"

expect_list() { echo "$(dirname "$0")/../../data/expectations/$1-mesa-22.3.txt"; }
# softpipe: every case bit-exact but the two its known defect reaches; a failure without a fails list, a pass
# with the checked-in one. llvmpipe: bit-exact throughout, with or without its (empty) list.
run 2 conform --driver softpipe
grep -q "18 cases: 16 bit-exact, 0 within bounds, 2 known defect, 0 failed" out.txt || fail "conform --driver softpipe: $(cat out.txt)"
grep -q "KNOWN DEFECT softpipe-3d-stale-tile at filter in frame-raw-wide" out.txt || fail "the wide raw frame: $(cat out.txt)"
grep -q "reproducer: pvtc reduce --suite default --case frame-raw-wide --driver softpipe" out.txt || fail "no reproducer command: $(cat out.txt)"
for d in softpipe llvmpipe; do
  run 0 conform --driver $d --expect "$(expect_list $d)" --report rep_$d
  grep -q "reference: driver model $d" err.txt || fail "conform --driver $d did not follow model $d: $(grep reference: err.txt)"
  for f in result.json junit.xml report.html; do [[ -s rep_$d/$f ]] || fail "conform --driver $d wrote no $f"; done
  [[ $d == llvmpipe ]] || grep -q "fails list .*: 2 expected, 0 new failures, 0 unexpected passes" out.txt ||
    fail "softpipe against its fails list: $(cat out.txt)"
done
grep -q "18 cases: 18 bit-exact" out.txt || fail "conform --driver llvmpipe: $(cat out.txt)"
[[ $(json_field rep_softpipe/result.json '["outcomes"]["expected"]') == 2 ]] || fail "softpipe: $(json_field rep_softpipe/result.json '["outcomes"]')"
grep -q '<skipped type="expected-failure"' rep_softpipe/junit.xml || fail "JUnit shows no expected failure"
grep -q 'known-defect softpipe-3d-stale-tile' rep_softpipe/report.html || fail "the report does not show the known defect"
grep -q 'pvtc reduce --suite default --case frame-raw-wide --driver softpipe' rep_softpipe/report.html || fail "the report has no reproducer command"
# The same list on llvmpipe: the cases it expects to fail pass there, an unexpected pass (exit 1).
run 1 conform --driver llvmpipe --filter 'frame-raw*' --expect "$(expect_list softpipe)"
grep -q "UNEXPECTED PASS: frame-raw-wide is bit-exact" out.txt || fail "no unexpected pass: $(cat out.txt)"
# A list that expects nothing on softpipe: two new failures (exit 2).
run 2 conform --driver softpipe --filter 'frame-raw*' --expect "$(expect_list llvmpipe)"
grep -q "NEW: KNOWN DEFECT softpipe-3d-stale-tile at filter in frame-raw-wide" out.txt || fail "no new failure: $(cat out.txt)"
# Each driver against the other's model: the first differing stage is the decode.
run 2 conform --driver softpipe --reference-model llvmpipe --filter frame-pvtc
grep -q "FAILED frame-pvtc at decode" out.txt || fail "llvmpipe model on softpipe: $(cat out.txt)"
run 2 conform --driver llvmpipe --reference-model softpipe --filter frame-epvtc
grep -q "FAILED frame-epvtc at decode" out.txt || fail "softpipe model on llvmpipe: $(cat out.txt)"

"$pvtc" generate jet --size 23x17x9 --steps 4 -o j.nrrd > /dev/null
"$pvtc" encode j.nrrd -f raw -o raw.pvtc > /dev/null
"$pvtc" encode j.nrrd -f pvtc --quality fast -o pvtc.pvtc > /dev/null
"$pvtc" encode j.nrrd -f epvtc --quality fast -o exact.pvtc > /dev/null
"$pvtc" encode j.nrrd -f epvtc --quality fast --ccc thesis -o thesis.pvtc > /dev/null
for f in raw pvtc exact thesis; do
  for layers in fixed8 float; do
    [[ $f == raw && $layers == float ]] && continue
    view=(--step 3 --rotate 33 -51 17 --size 67x45 --layers "$layers")
    run 0 render $f.pvtc --driver softpipe "${view[@]}" -o gl.png
    run 0 render $f.pvtc --driver softpipe --renderer reference "${view[@]}" -o ref.png
    grep -q "driver model softpipe" err.txt || fail "the reference did not take the softpipe model: $(cat err.txt)"
    cmp -s gl.png ref.png || fail "$f $layers: softpipe and its reference model write different PNGs"
    run 0 render $f.pvtc --renderer reference "${view[@]}" -o ref_llvmpipe.png
    [[ $f == raw || $layers == float ]] || ! cmp -s gl.png ref_llvmpipe.png || fail "$f: softpipe equals the llvmpipe model (the test cannot tell them apart)"
  done
done
# The player on softpipe: every step once, headless, with a screenshot; a window cannot take --driver.
run 0 play pvtc.pvtc --driver softpipe --size 40x30 --json play.json --screenshot shot.png
grep -q '"renderer": "softpipe"' play.json || fail "pvtc play --driver softpipe did not play on softpipe: $(head -c 300 play.json)"
[[ -s shot.png ]] || fail "pvtc play --driver softpipe wrote no screenshot"
run 64 play pvtc.pvtc --driver softpipe --window on

# Frames the float framebuffer model does not cover are refused, not guessed.
run 5 render pvtc.pvtc --driver softpipe --renderer reference --size 400x400 -o big.png
grep -q "tile cache" err.txt || fail "a 400x400 softpipe reference frame: $(cat err.txt)"

# One code path: with every optional GL feature off, llvmpipe renders the same bytes.
run 0 render exact.pvtc --step 1 --rotate 10 20 30 --size 50x40 -o all.png
PVTC_GL_FEATURES=baseline run 0 render exact.pvtc --step 1 --rotate 10 20 30 --size 50x40 -o baseline.png
cmp -s all.png baseline.png || fail "the baseline GL path renders other bytes than the full one"
PVTC_GL_FEATURES=baseline run 0 gpuinfo
grep -q "direct state access *not offered" out.txt || fail "baseline gpuinfo: $(grep 'state access' out.txt)"

# The full suite's frames that softpipe's float tiles cannot hold are "models": ["llvmpipe"]: skipped on
# softpipe, not failed, and reported as skipped (docs/conformance.md, "The full suite").
run 0 conform --suite full --driver softpipe --filter 'frame-viewport-*/1024x1024' --report skip
grep -q "^0 cases: .* 0 failed" out.txt && grep -q "^3 cases skipped: not for driver model softpipe" out.txt ||
  fail "softpipe does not skip the full suite's 1024x1024 frames: $(cat out.txt)"
python3 -c "
import json, xml.etree.ElementTree as ET
d = json.load(open('skip/result.json'))
assert d['counts']['skipped'] == 3 and len(d['skipped']) == 3 and d['passed'], d['counts']
s = ET.parse('skip/junit.xml').getroot().find('testsuite')
assert s.get('tests') == '3' and s.get('skipped') == '3' and len(s.findall('testcase/skipped')) == 3
" || fail "the skipped cases are not in result.json and junit.xml"

run 5 gpuinfo --driver nosuch
grep -q "softpipe" err.txt || fail "an unknown driver does not list what there is: $(cat err.txt)"
MESA_GL_VERSION_OVERRIDE=3.1 run 5 gpuinfo
grep -q "OpenGL 3.1" err.txt || fail "a 3.1 driver's refusal does not name its version: $(cat err.txt)"
run 64 render pvtc.pvtc --driver softpipe --device 0 -o x.png

finish
echo "softpipe: 3.3 core path, probes name the rows, default suite bit-exact on both drivers, renders identical"
