#!/usr/bin/env bash
# pvtc reduce on seeded GL faults (gl_faults.cpp, docs/reduce.md): each fault's failing default-suite case is
# reduced under the fault, and the reduced case keeps the fault's stage, both in reduce's verdict and when the
# folder's suite.json runs again under the same fault; without the fault the reduced case passes.
# Usage: reduce_faults.sh PATH/TO/pvtc SHIM SHIM PATH/TO/libpvtc_gl_faults.so
# ctest-labels: gl;conformance
source "$(dirname "$0")/lib.sh"
faults=$(realpath "${4:?the seeded-fault library}")
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}verify_asan_link_order=0"

# reduce FAULT CASE STAGE
reduce() {
  local fault=$1 name=$2 stage=$3 rc
  run_status rc env PVTC_GL_FAULT="$fault" LD_PRELOAD="$faults" "$pvtc" reduce --suite default --case "$name" \
    --driver llvmpipe -o "r-$fault"
  [[ $rc == 0 ]] || { cat out.txt err.txt >&2; fail "$fault: reduce exited $rc"; }
  grep -q "to failed at $stage:" out.txt || fail "$fault: $(cat out.txt)"
  grep -aq "pvtc-gl-fault: $fault applied [1-9]" err.txt || fail "$fault never took effect"
  run_status rc env PVTC_GL_FAULT="$fault" LD_PRELOAD="$faults" "$pvtc" conform --suite "r-$fault/suite.json" \
    --driver llvmpipe --reference-model llvmpipe --json
  [[ $rc == 2 ]] || fail "$fault: the reduced suite exited $rc under the fault"
  local got
  got=$(python3 -c 'import json; print(json.load(open("out.txt"))["cases"][0]["first_stage"])')
  [[ $got == "$stage" ]] || fail "$fault: the reduced case fails at $got, the fault's stage is $stage"
  run_status rc "$pvtc" conform --suite "r-$fault/suite.json" --driver llvmpipe
  [[ $rc == 0 ]] || fail "$fault: the reduced case fails without the fault too (exit $rc)"
  echo "$fault: $(grep -o 'reduced .*pixels' out.txt 2>/dev/null || true)$(head -1 "r-$fault/README.md")"
}

reduce blend-straight frame-pvtc blend
reduce dxt1-4colour frame-pvtc decode
reduce half-texel frame-pvtc coordinates
reduce ccc-before-filter frame-epvtc ccc
reduce trilinear-nearest frame-raw filter
