#!/usr/bin/env bash
# A process killed while writing, in `pvtc encode` and `pvtc golden generate`: the earlier file of that name
# is intact and nothing partial is under it; the killed writer's temporary (".NAME.tmp-HOST-PID-XXXXXX") is
# left, and the next write of the same name removes it (util/atomic_file.h).
# Usage: killed_writer.sh PATH/TO/pvtc
source "$(dirname "$0")/lib.sh"

head -c $((8 * 8 * 8 * 3)) /dev/urandom > small.raw
"$pvtc" encode small.raw --raw-extent 8x8x8 --raw-steps 3 -o out.pvtc > /dev/null
cp out.pvtc earlier.pvtc

# --- encode, SIGKILL from outside while the temporary grows. --quality max on 96^3 x 12 steps takes
# seconds even on a fast machine; the kill comes as soon as the temporary holds bytes.
head -c $((96 * 96 * 96 * 12)) /dev/urandom > big.raw
"$pvtc" encode big.raw --raw-extent 96x96x96 --raw-steps 12 --quality max -o out.pvtc > /dev/null 2>&1 &
pid=$!
for ((i = 0; i < 6000; ++i)); do
  tmp=$(temporaries .)
  [[ -n $tmp && -s $tmp ]] && break
  kill -0 "$pid" 2>/dev/null || fail "encode finished before it could be killed; enlarge big.raw"
  sleep 0.01
done
[[ -n $tmp ]] || fail "encode never created its temporary"
kill -KILL "$pid"
set +e; wait "$pid"; rc=$?; set -e
[[ $rc == 137 ]] || fail "the killed encode exited $rc, expected 137 (SIGKILL)"
cmp -s out.pvtc earlier.pvtc || fail "a killed encode changed the earlier out.pvtc"
[[ $(temporaries .) == "$tmp" ]] || fail "after the kill, expected the temporary $tmp, found: $(temporaries .)"

# --- encode killed by the kernel inside a write (SIGXFSZ at a 64 KiB limit, lib.sh dies_at_file_limit):
# deterministic, the same state a SIGKILL leaves.
run_status rc dies_at_file_limit 64 "$pvtc" encode big.raw --raw-extent 96x96x96 --raw-steps 12 -f raw -o out.pvtc
[[ $rc == 153 ]] || fail "encode at the file-size limit exited $rc, expected 153 (SIGXFSZ)"
cmp -s out.pvtc earlier.pvtc || fail "an encode killed in a write changed the earlier out.pvtc"
[[ $(temporaries . | wc -l) == 1 ]] || fail "expected one temporary after the second kill, found: $(temporaries .)"

# The next encode of the name cleans up both killed writers' temporaries and writes a good file.
"$pvtc" encode small.raw --raw-extent 8x8x8 --raw-steps 3 -f raw -o out.pvtc > /dev/null
[[ -z $(temporaries .) ]] || fail "the next encode left the stale temporaries: $(temporaries .)"
"$pvtc" verify out.pvtc > /dev/null || fail "the next encode's out.pvtc does not verify"

# --- golden generate, killed inside the PNG's write (its image is ~11 KiB, the limit 8 KiB). The set is
# written into a temporary directory beside it (".set.tmp-HOST-PID-XXXXXX") and renamed into place at the end
# (util/atomic_file.h AtomicDirectory): the earlier set is untouched, the killed writer's directory is left.
suite="$here/fault_suite.json"
"$pvtc" golden generate --suite "$suite" -o set > /dev/null
echo "an earlier image" > set/frame-raw-step0.png
cp -r set earlier-set
run_status rc dies_at_file_limit 8 "$pvtc" golden generate --suite "$suite" -o set
[[ $rc == 153 ]] || fail "golden generate at the file-size limit exited $rc, expected 153 (SIGXFSZ)"
diff -r set earlier-set > /dev/null || fail "a killed golden generate changed the earlier set"
[[ $(temporaries .) == .set.tmp-* ]] || fail "expected the set's temporary directory, found: $(temporaries .)"
[[ -n $(find "$(temporaries .)" -name '*frame-raw-step0.png*') ]] || fail "the killed set's temporary lacks its image"
"$pvtc" golden generate --suite "$suite" -o set > /dev/null
[[ -z $(temporaries .) ]] || fail "the next golden generate left the stale temporary: $(temporaries .)"
"$pvtc" golden check set > /dev/null || fail "the regenerated set does not check"

echo "killed writers: earlier files intact, the stale temporary removed by the next run"
