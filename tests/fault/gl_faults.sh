#!/usr/bin/env bash
# Seeded GL faults (gl_faults.cpp, docs/conformance.md "Seeded faults"): each fault the default suite
# catches must fail `pvtc conform --suite default` on llvmpipe with the right first differing stage, and the
# altered-block faults must name the block the fault altered. A fault that never took effect fails the test
# (the GLSL or GL call it rewrites has changed). The faults the default suite misses, and the full suite's
# kill rate, are measured by scripts/fault-table.sh.
# Usage: gl_faults.sh PATH/TO/pvtc SHIM SHIM PATH/TO/libpvtc_gl_faults.so
# ctest-labels: gl;conformance
source "$(dirname "$0")/lib.sh"
faults=$(realpath "${4:?the seeded-fault library}")
# Under the sanitizers (scripts/run-sanitizers.sh) the uninstrumented library is preloaded before ASan's
# runtime, which ASan refuses unless told that the order is intended.
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}verify_asan_link_order=0"

# expect FAULT STAGE [FILTER]: the first failed case of the suite fails at STAGE.
expect() {
  local fault=$1 stage=$2 filter=${3:-} rc
  run_status rc env PVTC_GL_FAULT="$fault" LD_PRELOAD="$faults" timeout 600 "$pvtc" conform --suite default \
    --driver llvmpipe --fail-fast --json ${filter:+--filter "$filter"}
  grep -aq "pvtc-gl-fault: $fault applied [1-9]" err.txt || fail "$fault never took effect: $(grep -a pvtc-gl-fault err.txt)"
  [[ $rc == 2 ]] || { tail -5 err.txt >&2; fail "$fault: conform exited $rc, expected 2 (a failed case)"; }
  local got
  got=$(python3 -c 'import json,sys; c=[c for c in json.load(open("out.txt"))["cases"] if c["verdict"]=="failed"]; print(c[0]["first_stage"] if c else "")')
  [[ $got == "$stage" ]] || fail "$fault: first differing stage $got, expected $stage"
  echo "$fault: caught at $got"
}

expect dxt1-4colour decode
expect ccc-before-filter ccc
expect ccc-thesis ccc
expect half-texel coordinates
expect blend-straight blend
expect front-to-back composite
expect transfer-nearest transfer
expect output-truncate output
expect slice-missing composite
expect trilinear-nearest filter

# The altered block: the decode stage names the block the library changed.
for fault in block-bit block-swap astc-block; do
  case=frame-pvtc
  [[ $fault == astc-block ]] && case=frame-astc-4x4-rgb
  expect "$fault" decode "$case"
  altered=$(grep -ao 'block [0-9]*,[0-9]*,[0-9]*' err.txt | head -1)
  named=$(python3 -c 'import json; print(" ".join(s["detail"] for c in json.load(open("out.txt"))["cases"] for s in c.get("stages", []) if s["probe"] == "upload"))')
  [[ -n $altered && $named == *"$altered "* ]] || fail "$fault altered $altered; the report says: $named"
  echo "$fault: $altered named"
done
