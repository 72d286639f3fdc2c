#!/usr/bin/env bash
# End to end: encode a raw animation into containers (every stage-1 codec), inspect them with info,
# check them with verify, export a group as DDS, and require verify to fail (exit 2) on a damaged copy
# and to say "not a container" (exit 4) on a file that is not one.
set -euo pipefail
source "$(dirname "$0")/lib.sh" "$@"

# 20x12x6 voxels x 7 steps of uint8, compressible but not constant.
steps=7 voxels=$((20 * 12 * 6))
(set +o pipefail; yes 'pvtc container test 0123456789' | head -c $((voxels * steps)) > in.raw)
raw=(--raw-extent 20x12x6 --raw-steps $steps)

for lzo in none fast best; do
  "$pvtc" encode in.raw "${raw[@]}" -f raw --lzo "$lzo" -o "a-$lzo.pvtc" > /dev/null
  expect_status 0 "$pvtc" verify "a-$lzo.pvtc"
  grep -q "OK, $steps of $steps groups good" out.txt || fail "verify of a-$lzo.pvtc: $(cat out.txt)"
done
cmp -s a-fast.pvtc a-best.pvtc && fail "LZO1X-1 and LZO1X-999 wrote identical files"

# info: header fields and one line per group.
"$pvtc" info a-fast.pvtc > info.txt
grep -q "format      raw, layout linear, stage 1 lzo1x-1" info.txt || fail "info: $(cat info.txt)"
grep -q "extent      20x12x6" info.txt || fail "info lacks the extent"
grep -q "steps       $steps in $steps groups" info.txt || fail "info lacks the step count"
"$pvtc" info --json a-none.pvtc > info.json
grep -q '"stage1": "none"' info.json || fail "info --json: $(head -c 400 info.json)"
grep -q "\"decoded_bytes\": $((voxels * steps))" info.json || fail "info --json totals"

# The uncompressed container's payloads are the input bytes themselves: the file ends with the last step.
tail -c $voxels a-none.pvtc | cmp -s - <(tail -c $voxels in.raw) || fail "the last raw group is not the last step"

# export: a DDS volume of one group, its payload being that step's bytes.
"$pvtc" export a-fast.pvtc --group 3 -o g3.dds > /dev/null
[[ $(stat -c %s g3.dds) == $((128 + voxels)) ]] || fail "g3.dds has $(stat -c %s g3.dds) bytes"
tail -c $voxels g3.dds | cmp -s - <(head -c $((voxels * 4)) in.raw | tail -c $voxels) || fail "g3.dds payload"
expect_status 64 "$pvtc" export a-fast.pvtc --group $steps -o bad.dds

# A damaged copy: one payload byte changed fails verify with exit 2 and names the group.
cp a-fast.pvtc bad.pvtc
size=$(stat -c %s bad.pvtc)
at=$((size - 5))
old=$(od -An -tu1 -j $at -N1 bad.pvtc | tr -d ' ')
printf "\\$(printf '%03o' $(((old ^ 0x5a) & 255)))" | dd of=bad.pvtc bs=1 seek=$at conv=notrunc status=none
expect_status 2 "$pvtc" verify bad.pvtc
grep -q "group 6 (step 6): checksum mismatch" out.txt || fail "verify output: $(cat out.txt)"
expect_status 2 "$pvtc" verify --json bad.pvtc
grep -q '"result": "DAMAGED"' out.txt || fail "verify --json: $(cat out.txt)"

# Truncated: still a container by its magic, so damaged (2); not a container at all: 4.
head -c $((size / 2)) a-fast.pvtc > cut.pvtc
expect_status 2 "$pvtc" verify cut.pvtc
grep -q "truncated" out.txt || fail "verify of a truncated file: $(cat out.txt)"
echo "not a container" > text.pvtc
expect_status 4 "$pvtc" verify text.pvtc
expect_status 4 "$pvtc" verify missing.pvtc
expect_status 4 "$pvtc" info text.pvtc

# A generated data set (pvtc generate, NRRD) through every format: the block formats' payload sizes
# are known: 6 x 5 blocks (ceil(22/4) x ceil(18/4)) per layer, 8 layers, 8 or 16 bytes per block.
"$pvtc" generate vortex --size 22x18x8 --steps 5 -o v.nrrd > /dev/null
for f in raw pvtc epvtc; do
  "$pvtc" encode v.nrrd -f "$f" --lzo fast -o "v-$f.pvtc" > /dev/null
  expect_status 0 "$pvtc" verify "v-$f.pvtc"
done
groups_of() { "$pvtc" info "$1" | sed -n 's/^steps *[0-9]* in \([0-9]*\) groups$/\1/p'; }
[[ $(groups_of v-raw.pvtc) == 5 && $(groups_of v-pvtc.pvtc) == 2 && $(groups_of v-epvtc.pvtc) == 2 ]] ||
  fail "group counts $(groups_of v-raw.pvtc) $(groups_of v-pvtc.pvtc) $(groups_of v-epvtc.pvtc)"
# Into files, not a pipe: under pipefail, grep -q leaving at its first match can end the writer with SIGPIPE.
"$pvtc" info --json v-pvtc.pvtc > info.json
grep -q '"decoded_bytes": 1920,' info.json || fail "a PVTC group is not 6*5*8*8 bytes"
"$pvtc" info --json v-epvtc.pvtc > info.json
grep -q '"decoded_bytes": 3840,' info.json || fail "an E-PVTC group is not 6*5*8*16 bytes"
"$pvtc" export v-epvtc.pvtc --group 1 -o e1.dds > /dev/null
[[ $(stat -c %s e1.dds) == $((128 + 3840)) ]] || fail "e1.dds has $(stat -c %s e1.dds) bytes"
[[ $(head -c 88 e1.dds | tail -c 4) == DXT3 ]] || fail "e1.dds is not DXT3"
"$pvtc" export v-pvtc.pvtc --group 0 --dx10 -o p0.dds > /dev/null
[[ $(stat -c %s p0.dds) == $((148 + 1920)) ]] || fail "p0.dds has $(stat -c %s p0.dds) bytes"
[[ $(head -c 88 p0.dds | tail -c 4) == DX10 ]] || fail "p0.dds has no DX10 header"

# encode refuses to overwrite its input.
cp a-fast.pvtc self.pvtc
expect_status 64 "$pvtc" encode self.pvtc -f raw -o self.pvtc
cmp -s self.pvtc a-fast.pvtc || fail "encode touched its input"
echo "container CLI: all checks passed"
