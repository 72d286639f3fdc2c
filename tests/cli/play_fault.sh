#!/usr/bin/env bash
# ctest-labels: gl;fault
# End to end, issue #8: pvtc play on a container damaged before the play and WHILE it plays (--loop, the
# file overwritten in place or truncated after frames were shown). The bad group is named (file, group,
# its steps, the problem); --on-error stop (default) ends with exit 4, --on-error skip reports every skipped
# group and exits 1; the player never hangs (each run must end within a timeout) and never crashes.
set -euo pipefail
pvtc=$1
dir=$(mktemp -d)
pid=
trap '[[ -n $pid ]] && kill -9 $pid 2> /dev/null; rm -rf "$dir"' EXIT
cd "$dir"

fail() { echo "FAIL: $*" >&2; exit 1; }
expect_status() {  # expect_status WANT command...
  local want=$1; shift
  set +e; timeout 60 "$@" > out.txt 2> err.txt; local got=$?; set -e
  [[ $got == "$want" ]] || { cat out.txt err.txt >&2; fail "'$*' exited $got, expected $want"; }
}
offset() { python3 -c "import json; print(json.load(open('info.json'))['groups'][$1]['offset'])"; }
damage() {  # damage FILE OFFSET: flips 16 bytes in place (same inode, as another writer would)
  python3 - "$1" "$2" <<'PY'
import sys
with open(sys.argv[1], "r+b") as f:
    f.seek(int(sys.argv[2])); b = f.read(16); f.seek(int(sys.argv[2])); f.write(bytes(x ^ 0x5A for x in b))
PY
}
# play_bg FILE ARGS...: plays FILE in a loop in the background, returns once frames have been shown.
play_bg() {
  # Emptied here, not by the background job's redirection: that runs in the child, possibly after the first
  # grep below, which would then find the previous play's "first frame shown" (seen under the sanitizers,
  # whose start-up is slow enough for the file to be cut before this play opened it).
  : > out.txt
  : > err.txt
  "$pvtc" play "$@" --size 16x16 --loop --cache cold > out.txt 2> err.txt &
  pid=$!
  for i in $(seq 300); do
    grep -q "first frame shown" err.txt && { sleep 0.5; return; }
    kill -0 $pid 2> /dev/null || { cat err.txt >&2; fail "play $* ended before showing a frame"; }
    sleep 0.1
  done
  fail "play $* showed no frame in 30 s"
}
# wait_bg WANT: the background play must end by itself within 20 s with status WANT.
wait_bg() {
  for i in $(seq 200); do kill -0 $pid 2> /dev/null || break; sleep 0.1; done
  kill -0 $pid 2> /dev/null && { kill -9 $pid; cat err.txt >&2; fail "the player hung after the file changed"; }
  set +e; wait $pid; local got=$?; set -e
  pid=
  [[ $got == "$1" ]] || { cat out.txt err.txt >&2; fail "the background play exited $got, expected $1"; }
}
frames_before_stop() { sed -n 's/^pvtc play: stopped after \([0-9]*\) frames$/\1/p' err.txt; }

# 30 steps of E-PVTC with LZO: 10 groups of three steps.
"$pvtc" generate vortex --size 20x16x12 --steps 30 -o v.nrrd > /dev/null
"$pvtc" encode v.nrrd -f epvtc --quality fast --lzo fast -o v.pvtc > /dev/null
"$pvtc" info v.pvtc --json > info.json

# (a) Damaged before the play: stop names the group; skip skips it once per pass and exits 1.
cp v.pvtc bad.pvtc
damage bad.pvtc $(($(offset 2) + 3))
for pipe in serial threaded; do
  expect_status 4 "$pvtc" play bad.pvtc --size 16x16 --pipeline $pipe
  grep -q "^pvtc: error: bad.pvtc: cannot play step 6: group 2 (steps 6-8): checksum mismatch" err.txt ||
    fail "damaged group, stop ($pipe): $(cat err.txt)"
  [[ $(frames_before_stop) == 6 ]] || fail "frames before the damaged group ($pipe): $(cat err.txt)"
  expect_status 1 "$pvtc" play bad.pvtc --size 16x16 --pipeline $pipe --on-error skip --frames 60 --json s.json
  [[ $(grep -c "^pvtc: warning: bad.pvtc: skipping a damaged group: group 2 (steps 6-8): checksum mismatch" err.txt) == 2 ]] ||
    fail "damaged group, skip ($pipe): $(cat err.txt)"
  grep -q "54 frames" out.txt && grep -q "skipped 2 damaged group loads (6 frames not rendered)" out.txt ||
    fail "skip statistics ($pipe): $(cat out.txt)"
  python3 -c "
import json; s = json.load(open('s.json'))
assert s['skipped_groups'] == 2 and s['skipped_frames'] == 6 and s['staging_bytes_left'] == 0, s
assert all(not 6 <= f['step'] <= 8 for f in s['per_frame'])" || fail "skip JSON ($pipe)"
done

# (b) Damaged WHILE playing: bytes of group 4 overwritten in place.
cp v.pvtc live.pvtc
play_bg live.pvtc
damage live.pvtc $(($(offset 4) + 7))
wait_bg 4
grep -q "^pvtc: error: live.pvtc: cannot play step 12: group 4 (steps 12-14): checksum mismatch" err.txt ||
  fail "overwritten while playing: $(cat err.txt)"
(($(frames_before_stop) > 0)) || fail "no frame before the damage: $(cat err.txt)"

# Truncated while playing, in the middle of group 7.
cp v.pvtc live.pvtc
play_bg live.pvtc --pipeline serial
truncate -s $(($(offset 7) + 5)) live.pvtc
wait_bg 4
# The cut makes groups 7-9 unreadable; which one the looping player needs first depends on where it is.
grep -Eq "^pvtc: error: live.pvtc: cannot play step (21: cannot read group 7 \(steps 21-23\)|24: cannot read group 8 \(steps 24-26\)|27: cannot read group 9 \(steps 27-29\)): the file ended early" err.txt ||
  fail "truncated while playing: $(cat err.txt)"

# Truncated while playing, skip: groups 7-9 are skipped on every pass until Ctrl-C; then exit 1.
cp v.pvtc live.pvtc
play_bg live.pvtc --on-error skip
truncate -s $(($(offset 7) + 5)) live.pvtc
for i in $(seq 200); do (($(grep -c "cannot read group 9" err.txt) >= 2)) && break; sleep 0.1; done
kill -INT $pid
wait_bg 1
for g in "7 (steps 21-23)" "8 (steps 24-26)" "9 (steps 27-29)"; do
  grep -q "^pvtc: warning: live.pvtc: skipping a damaged group: cannot read group $g: the file ended early" err.txt ||
    fail "truncated, skip: group $g not reported: $(cat err.txt)"
done
grep -q "group [0-6] (steps" err.txt && fail "truncated, skip: an intact group was skipped: $(cat err.txt)"
grep -q "damaged group loads" out.txt || fail "truncated, skip: no statistics: $(cat out.txt)"

# Every payload gone while playing, skip: nothing left to play ends the play by itself (exit 4).
cp v.pvtc live.pvtc
play_bg live.pvtc --on-error skip
truncate -s $(offset 0) live.pvtc
wait_bg 4
grep -q "^pvtc: error: live.pvtc: no group can be played: the last 10 loads failed" err.txt ||
  fail "all payloads gone, skip: $(cat err.txt)"

expect_status 64 "$pvtc" play v.pvtc --on-error ignore
expect_status 0 "$pvtc" play --help
grep -q -- "--on-error" out.txt && grep -q -- "--window" out.txt || fail "help lacks --on-error or --window"
echo "play_fault: all checks passed"
