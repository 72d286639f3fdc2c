#!/usr/bin/env bash
# Encoding in parts (docs/importers.md, "Encoding in parts"): pvtc encode --part K/N on each part, then
# pvtc merge in any order, gives the container one encode gives, byte for byte, for a streamed NRRD and a
# sequence, with LZO; merge refuses a missing, duplicate, foreign or damaged part, naming it, and leaves no
# output; bad --part values are usage errors.
set -euo pipefail
source "$(dirname "$0")/lib.sh" "$@"
count_failures

"$pvtc" generate vortex --size 40x36x20 --steps 10 --float -o v.nrrd > /dev/null
expect_status 0 "$pvtc" encode v.nrrd -f epvtc --lzo fast -o one.pvtc
for n in 1 3 5; do
  parts=()
  for ((k = n; k >= 1; k--)); do
    expect_status 0 "$pvtc" encode v.nrrd -f epvtc --lzo fast --part "$k/$n" -o "p$k-$n.part"
    grep -q "part $k of $n" out.txt || fail "encode --part $k/$n: $(cat out.txt)"
    parts+=("p$k-$n.part")
  done
  expect_status 0 "$pvtc" merge "${parts[@]}" -o merged.pvtc
  cmp -s one.pvtc merged.pvtc || fail "$n parts merged differ from one encode"
done

expect_status 64 "$pvtc" merge p1-3.part p3-3.part -o bad.pvtc
grep -q "part 2 of 3 is missing" err.txt || fail "a missing part: $(cat err.txt)"
expect_status 64 "$pvtc" merge p1-3.part p2-3.part p2-3.part p3-3.part -o bad.pvtc
grep -q "both part 2 of 3" err.txt || fail "a duplicate part: $(cat err.txt)"
expect_status 0 "$pvtc" encode v.nrrd -f pvtc --lzo fast --part 2/3 -o pvtc2.part
expect_status 64 "$pvtc" merge p1-3.part pvtc2.part p3-3.part -o bad.pvtc
grep -q "pvtc2.part is a part of an encode with other settings" err.txt || fail "another format: $(cat err.txt)"
cp v.nrrd w.nrrd  # the same voxels under another name: another input all the same
expect_status 0 "$pvtc" encode w.nrrd -f epvtc --lzo fast --part 2/3 -o w2.part
expect_status 64 "$pvtc" merge p1-3.part w2.part p3-3.part -o bad.pvtc
grep -q "w2.part is a part of another input" err.txt || fail "another input: $(cat err.txt)"
head -c 300 p2-3.part > short.part
expect_status 4 "$pvtc" merge p1-3.part short.part p3-3.part -o bad.pvtc
grep -q "short.part: is not a whole part file" err.txt || fail "a truncated part: $(cat err.txt)"
[[ ! -e bad.pvtc ]] || fail "a refused merge left bad.pvtc"
for bad in 0/3 4/3 3 x/y; do
  expect_status 64 "$pvtc" encode v.nrrd --part "$bad" -o x.part
  grep -q -- "--part wants K/N" err.txt || fail "--part $bad: $(cat err.txt)"
done
[[ ! -e x.part ]] || fail "a refused --part left x.part"
finish
