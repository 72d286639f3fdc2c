#!/usr/bin/env bash
# The seeded-fault table of docs/conformance.md: every fault of tests/fault/gl_faults.cpp against each suite
# and driver, caught or missed, the first differing stage, and for the altered-block faults the block the
# report names; then the kill rate per suite and driver. A caught fault stops at its first failed case
# (--fail-fast); a missed one runs the whole suite.
# Usage: scripts/fault-table.sh BUILD_DIR [SUITE...] (default: default full); PVTC_FAULT_DRIVERS (default
# "llvmpipe softpipe"). Prints a Markdown table on stdout, progress on stderr.
set -euo pipefail
build=$(realpath "${1:?usage: fault-table.sh BUILD_DIR [SUITE...]}"); shift
suites=("${@:-default full}")
[[ $# -gt 0 ]] || suites=(default full)
pvtc=$build/cli/pvtc
lib=$build/tests/fault/libpvtc_gl_faults.so
[[ -x $pvtc && -f $lib ]] || { echo "fault-table: build pvtc and pvtc_gl_faults in $build first" >&2; exit 64; }
read -r -a drivers <<<"${PVTC_FAULT_DRIVERS:-llvmpipe softpipe}"
faults=$(PVTC_GL_FAULT=? LD_PRELOAD=$lib "$pvtc" gpuinfo 2>&1 >/dev/null | awk '/^  /{print $1}' || true)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

declare -A caught total
printf '| fault |'; for s in "${suites[@]}"; do for d in "${drivers[@]}"; do printf ' %s, %s |' "$s" "$d"; done; done; echo
printf '|---|'; for s in "${suites[@]}"; do for d in "${drivers[@]}"; do printf -- '---|'; done; done; echo
for f in $faults; do
  printf '| %s |' "$f"
  for s in "${suites[@]}"; do
    for d in "${drivers[@]}"; do
      echo "fault-table: $f, suite $s, $d" >&2
      t0=$SECONDS
      set +e
      PVTC_GL_FAULT=$f LD_PRELOAD=$lib "$pvtc" conform --suite "$s" --driver "$d" --fail-fast --json \
        >"$work/out.json" 2>"$work/err.txt"
      rc=$?
      set -e
      applied=$(grep -ao "applied [0-9]*" "$work/err.txt" | awk '{print $2}' | head -1)
      cell=$(python3 - "$work/out.json" "$rc" "${applied:-0}" "$work/err.txt" <<'PY'
import json, re, sys
path, rc, applied, err = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4]
if applied == 0:
    print("n/a (does not apply)"); sys.exit()
try:
    cases = json.load(open(path))["cases"]
except Exception:
    print(f"error (exit {rc})"); sys.exit()
failed = [c for c in cases if c["verdict"] == "failed"]
if not failed:
    print("**missed**"); sys.exit()
c = failed[0]
cell = f"caught: {c['first_stage']} ({c['name']})"
for s in c.get("stages", []):
    m = re.search(r"block (\d+,\d+,\d+)", s.get("detail", "")) if s.get("probe") == "upload" else None
    if m:
        cell += f", block {m.group(1)}"
        alt = re.search(r"block (\d+,\d+,\d+) of", open(err, errors="replace").read())
        if alt: cell += " (altered: " + alt.group(1) + ")"
        break
print(cell)
PY
)
      echo "fault-table:   $cell ($((SECONDS - t0)) s)" >&2
      printf ' %s |' "$cell"
      key="$s, $d"
      if [[ $cell != n/a* ]]; then total[$key]=$(( ${total[$key]:-0} + 1 )); fi
      if [[ $cell == caught* ]]; then caught[$key]=$(( ${caught[$key]:-0} + 1 )); fi
    done
  done
  echo
done
echo
for s in "${suites[@]}"; do
  for d in "${drivers[@]}"; do
    key="$s, $d"
    echo "- kill rate, suite $s on $d: ${caught[$key]:-0} of ${total[$key]:-0} applicable faults caught"
  done
done
