#!/usr/bin/env bash
# ctest-labels: gl
# End to end: pvtc play on small containers of every format, with and without LZO, serial and threaded,
# warm and cold cache, cached and direct reads; the JSON statistics hold one entry per frame showing step f mod T; --no-render
# times the data path alone; a damaged group stops the play (exit 4) naming the step and the group;
# bad options exit 64.
set -euo pipefail
source "$(dirname "$0")/lib.sh" "$@"

steps=7
"$pvtc" generate vortex --size 20x16x12 --steps $steps -o v.nrrd > /dev/null
for f in raw pvtc epvtc; do
  for lzo in none fast; do
    "$pvtc" encode v.nrrd -f $f --quality fast --lzo $lzo -o "v-$f-$lzo.pvtc" > /dev/null
  done
done

for f in raw pvtc epvtc; do
  for lzo in none fast; do
    for pipe in serial threaded; do
      expect_status 0 "$pvtc" play "v-$f-$lzo.pvtc" --size 32x32 --pipeline $pipe \
        --frames 10 --json s.json
      grep -q "10 frames" out.txt || fail "play $f $lzo $pipe: $(cat out.txt)"
      python3 - "$f" "$lzo" "$pipe" <<'PY' || fail "JSON of $f $lzo $pipe"
import json, sys
s = json.load(open("s.json"))
f, lzo, pipe = sys.argv[1:]
assert s["format"] == f and s["pipeline"] == pipe, s
assert s["stage1"] == ("none" if lzo == "none" else "lzo1x-1"), s["stage1"]
assert s["frames"] == 10 and len(s["per_frame"]) == 10
assert [fr["step"] for fr in s["per_frame"]] == [i % 7 for i in range(10)]
per_group = 1 if f == "raw" else 3
groups_seen = [fr["group"] for fr in s["per_frame"] if fr["uploaded"]]
want = [0, 1, 2, 3, 4, 5, 6, 0, 1, 2] if f == "raw" else [0, 1, 2, 0]
assert groups_seen == want, groups_seen
assert s["fps"]["mean"] > 0 and s["fps"]["worst"] <= s["fps"]["median"]
assert 0 < s["pipeline_efficiency"] <= 1.5, s["pipeline_efficiency"]
assert s["viewport"] == [32, 32]
PY
    done
  done
done

# ASTC (2D footprints: a 2D array of ASTC blocks) streams with LZO like the others: 5x5 with 4 steps a group
# (7 steps: two groups, the last padded), 6x6 with 3; a 3D footprint is refused naming the GL extension.
"$pvtc" encode v.nrrd -f astc --footprint 5x5 --group-steps 4 --quality fast --lzo fast -o v-astc.pvtc > /dev/null
"$pvtc" encode v.nrrd -f astc --footprint 6x6 --group-steps 3 --quality fast --lzo fast -o v-astc3.pvtc > /dev/null
for file in v-astc.pvtc v-astc3.pvtc; do
  expect_status 0 "$pvtc" play $file --size 32x32 --frames 10 --json s.json
  grep -q "10 frames" out.txt || fail "play $file: $(cat out.txt)"
  python3 - $file <<'PY' || fail "JSON of play $file"
import json, sys
s = json.load(open("s.json"))
four = sys.argv[1] == "v-astc.pvtc"
assert s["format"] == ("astc-5x5-rgba" if four else "astc-6x6-rgb"), s["format"]
assert s["stage1"] == "lzo1x-1", s["stage1"]
assert [fr["step"] for fr in s["per_frame"]] == [i % 7 for i in range(10)]
groups_seen = [fr["group"] for fr in s["per_frame"] if fr["uploaded"]]
assert groups_seen == ([0, 1, 0] if four else [0, 1, 2, 0]), groups_seen
PY
done
"$pvtc" encode v.nrrd -f astc --footprint 4x4x4 --group-steps 4 --quality fast -o v-astc3d.pvtc > /dev/null
expect_status 5 "$pvtc" play v-astc3d.pvtc --size 32x32 --frames 2
grep -q "GL_OES_texture_compression_astc" err.txt || fail "3D ASTC play: $(cat err.txt)"
expect_status 5 "$pvtc" render v-astc3d.pvtc --renderer gl -o r.png
grep -q "GL_OES_texture_compression_astc" err.txt || fail "3D ASTC render --renderer gl: $(cat err.txt)"
expect_status 0 "$pvtc" render v-astc3d.pvtc --renderer reference -o r.png --step 3

# Cold cache: the drop is measured and reported.
expect_status 0 "$pvtc" play v-pvtc-fast.pvtc --size 32x32 --cache cold --json c.json
grep -q "cache drop:" out.txt || fail "cold cache not reported: $(cat out.txt)"
python3 -c "import json; c = json.load(open('c.json'))['cache']; assert c['mode'] == 'cold' and 0 <= c['resident_after'] <= 1, c"

# The data path alone.
expect_status 0 "$pvtc" play v-epvtc-fast.pvtc --no-render --frames 21
grep -q "21 frames (9 uploads)" out.txt || fail "--no-render: $(cat out.txt)"
! grep -q "median" out.txt || fail "--no-render prints an fps median: $(cat out.txt)"

# Direct reads (O_DIRECT): the same groups, reported as direct; where the file system refuses them, exit 5
# naming the problem.
set +e
"$pvtc" play v-epvtc-fast.pvtc --no-render --frames 21 --io direct --json d.json \
  > out.txt 2> err.txt
status=$?
set -e
if ((status == 0)); then
  grep -q "21 frames (9 uploads)" out.txt && grep -q "direct reads" out.txt || fail "--io direct: $(cat out.txt)"
  python3 -c "import json; s = json.load(open('d.json')); assert s['io'] == 'direct' and s['uploads'] == 9, s['io']"
else
  ((status == 5)) && grep -q "direct reads (O_DIRECT) are not supported" err.txt || fail "--io direct exit $status: $(cat err.txt)"
fi

# A damaged group: exit 4, naming the step and the group; nothing after it is played.
cp v-pvtc-none.pvtc bad.pvtc
size=$(stat -c %s bad.pvtc)
at=$((size - 5))
old=$(od -An -tu1 -j $at -N1 bad.pvtc | tr -d ' ')
printf "\\$(printf '%03o' $(((old ^ 0x5a) & 255)))" | dd of=bad.pvtc bs=1 seek=$at conv=notrunc status=none
for pipe in serial threaded; do
  expect_status 4 "$pvtc" play bad.pvtc --size 16x16 --pipeline $pipe
  grep -q "cannot play step 6: group 2 (step 6): checksum mismatch" err.txt || fail "damaged group ($pipe): $(cat err.txt)"
done

# Bad options.
expect_status 64 "$pvtc" play v-raw-none.pvtc --size 0x5
expect_status 64 "$pvtc" play v-raw-none.pvtc --pipeline parallel
expect_status 64 "$pvtc" play v-raw-none.pvtc --frames 3 --loop
expect_status 64 "$pvtc" play v-raw-none.pvtc --tf no-such-preset
expect_status 64 "$pvtc" play v-raw-none.pvtc --io mmap
expect_status 0 "$pvtc" play --help
grep -q -- "--pipeline" out.txt || fail "help lacks --pipeline"
echo "play: all checks passed"
