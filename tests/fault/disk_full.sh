#!/usr/bin/env bash
# A write that fails part-way, as on a full disk, in `pvtc encode` and `pvtc golden generate`: the run
# exits 4 with a message naming the file and the error, the earlier file of that name is byte-identical
# afterwards, and no temporary is left (the writer removes its own). The failure is RLIMIT_FSIZE with
# SIGXFSZ ignored (lib.sh with_file_limit): writes fail with EFBIG where a full disk gives ENOSPC.
# Usage: disk_full.sh PATH/TO/pvtc
source "$(dirname "$0")/lib.sh"

# --- encode: the container is ~256 KiB, the limit 64 KiB.
head -c $((64 * 64 * 64 * 6)) /dev/urandom > big.raw
head -c $((8 * 8 * 8 * 3)) /dev/urandom > small.raw
"$pvtc" encode small.raw --raw-extent 8x8x8 --raw-steps 3 -o out.pvtc > /dev/null
cp out.pvtc earlier.pvtc
for format in pvtc raw; do
  run_status rc with_file_limit 64 "$pvtc" encode big.raw --raw-extent 64x64x64 --raw-steps 6 -f "$format" \
    --quality fast -o out.pvtc
  [[ $rc == 4 ]] || { cat out.txt err.txt >&2; fail "encode -f $format into a full disk exited $rc, expected 4"; }
  grep -q "out.pvtc" err.txt || fail "encode -f $format: the message does not name the file: $(cat err.txt)"
  grep -q "File too large" err.txt || fail "encode -f $format: the message does not give the error: $(cat err.txt)"
  cmp -s out.pvtc earlier.pvtc || fail "encode -f $format into a full disk changed the earlier out.pvtc"
  [[ -z $(temporaries .) ]] || fail "encode -f $format left a temporary: $(temporaries .)"
done
"$pvtc" verify out.pvtc > /dev/null || fail "the earlier out.pvtc no longer verifies"

# --- golden generate: the suite's one PNG is ~11 KiB, the limit 8 KiB. The set is written into a temporary
# directory beside it and renamed into place at the end, so a failed image leaves the earlier set whole.
suite="$here/fault_suite.json"
"$pvtc" golden generate --suite "$suite" -o set > /dev/null
png=set/frame-raw-step0.png
[[ $(stat -c %s "$png") -gt 8192 ]] || fail "$png is too small for the 8 KiB limit; enlarge fault_suite.json"
echo "an earlier image" > "$png"
cp -r set earlier-set
run_status rc with_file_limit 8 "$pvtc" golden generate --suite "$suite" -o set
[[ $rc == 4 ]] || { cat out.txt err.txt >&2; fail "golden generate into a full disk exited $rc, expected 4"; }
grep -q "frame-raw-step0.png" err.txt || fail "golden generate: the message does not name the file: $(cat err.txt)"
grep -q "File too large" err.txt || fail "golden generate: the message does not give the error: $(cat err.txt)"
diff -r set earlier-set > /dev/null || fail "golden generate into a full disk changed the earlier set"
[[ -z $(temporaries set) && -z $(temporaries .) ]] ||
  fail "golden generate left a temporary: $(temporaries set) $(temporaries .)"

echo "full disk: encode and golden generate exit 4 naming the file, earlier files intact, no temporaries"
