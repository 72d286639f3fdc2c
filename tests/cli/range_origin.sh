#!/usr/bin/env bash
# Where the range came from, recorded in the container (docs/container-format.md, flags bits 1-2): pvtc info
# says "from the data" for a range pass or 8-bit codes (a version-1 file), "from --range" for a given range
# (version 2), in text and JSON; a container re-encoded keeps its origin; parts carry it and merge to the
# bytes of one encode. Needs /usr/bin/python3 (JSON).
set -euo pipefail
source "$(dirname "$0")/lib.sh" "$@"
require_tools /usr/bin/python3
count_failures
version() { od -An -tu2 -j4 -N2 "$1" | tr -d ' '; }
origin() { /usr/bin/python3 -c "import json,sys; print(json.load(open('$1'))['range']['origin'])"; }

"$pvtc" generate vortex --size 24x20x16 --steps 7 --float -o v.nrrd > /dev/null
run 0 encode v.nrrd -f pvtc -o data.pvtc
grep -q "(range pass)" out.txt || fail "encode: $(cat out.txt)"
[[ $(version data.pvtc) == 1 ]] || fail "a range from the data wrote version $(version data.pvtc)"
run 0 info data.pvtc
grep -q "^range .*(originally float32, from the data)$" out.txt || fail "info: $(grep range out.txt)"

run 0 encode v.nrrd -f pvtc --range 0:500 -o given.pvtc
grep -q "range 0 .. 500 (given)" out.txt || fail "encode --range: $(cat out.txt)"
[[ $(version given.pvtc) == 2 ]] || fail "a given range wrote version $(version given.pvtc)"
run 0 info given.pvtc
grep -q "^range       0 .. 500 (originally float32, from --range)$" out.txt || fail "info: $(grep range out.txt)"
run 0 info --json given.pvtc
[[ $(origin out.txt) == given ]] || fail "info --json origin: $(origin out.txt)"
run 0 info --json data.pvtc
[[ $(origin out.txt) == data ]] || fail "info --json origin of data.pvtc: $(origin out.txt)"

# A container as input: its range and its origin pass on.
run 0 encode given.pvtc -f epvtc -o again.pvtc
run 0 info --json again.pvtc
[[ $(origin out.txt) == given ]] || fail "a re-encoded given range: $(origin out.txt)"
run 0 encode data.pvtc -f raw -o again_data.pvtc
[[ $(version again_data.pvtc) == 1 ]] || fail "a re-encoded range from the data wrote version 2"

# Parts of a --range encode merge to the bytes of one; a part of another origin is refused.
for k in 1 2; do run 0 encode v.nrrd -f pvtc --range 0:500 --part "$k/2" -o "g$k.part"; done
run 0 merge g2.part g1.part -o merged.pvtc
cmp -s merged.pvtc given.pvtc || fail "merged --range parts differ from one encode"
# float32 values 0..100: the range pass finds 0..100, so --range 0:100 differs in the origin only.
/usr/bin/python3 -c "
import numpy as np
np.linspace(0, 100, 8 * 8 * 8 * 4, dtype=np.float32).tofile('r.raw')"
raw=(r.raw --raw-extent 8x8x8 --raw-type float32 --raw-steps 4 -f raw)
run 0 encode "${raw[@]}" --part 1/2 -o d1.part
run 0 encode "${raw[@]}" --range 0:100 --part 2/2 -o r2.part
run 0 encode "${raw[@]}" --part 2/2 -o d2.part
cmp -s d2.part r2.part && fail "parts of another range origin are the same bytes"
run 64 merge d1.part r2.part -o bad.pvtc
grep -q "r2.part is a part of an encode with other settings.*range or its origin" err.txt ||
  fail "parts of two origins: $(cat err.txt)"
[[ ! -e bad.pvtc ]] || fail "a refused merge left bad.pvtc"
run 0 merge d1.part d2.part -o good.pvtc
finish
