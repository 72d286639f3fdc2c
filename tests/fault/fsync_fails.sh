#!/usr/bin/env bash
# fsync failing after every write succeeded (a full disk with delayed allocation, NFS), through the
# LD_PRELOAD shim fail_fsync.c: `pvtc encode` and `pvtc golden generate` exit 4 naming the file and
# "fsync failed: No space left on device", the earlier file is byte-identical, no temporary is left.
# Usage: fsync_fails.sh PATH/TO/pvtc PATH/TO/libpvtc_fail_fsync.so
source "$(dirname "$0")/lib.sh"
[[ -n $shim ]] || fail "usage: fsync_fails.sh PATH/TO/pvtc PATH/TO/libpvtc_fail_fsync.so"
# A sanitized pvtc wants its runtime first in the library list; the shim only wraps two libc calls.
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}verify_asan_link_order=0"
mkdir out
faulty() { env LD_PRELOAD="$shim" PVTC_FAULT_FSYNC_DIR="$work/out" "$@"; }

head -c $((8 * 8 * 8 * 3)) /dev/urandom > small.raw
"$pvtc" encode small.raw --raw-extent 8x8x8 --raw-steps 3 -o out/out.pvtc > /dev/null
cp out/out.pvtc earlier.pvtc
head -c $((16 * 16 * 16 * 3)) /dev/urandom > other.raw
run_status rc faulty "$pvtc" encode other.raw --raw-extent 16x16x16 --raw-steps 3 -o out/out.pvtc
[[ $rc == 4 ]] || { cat out.txt err.txt >&2; fail "encode with a failing fsync exited $rc, expected 4"; }
grep -q "out.pvtc: fsync failed: No space left on device" err.txt || fail "encode: the message: $(cat err.txt)"
cmp -s out/out.pvtc earlier.pvtc || fail "encode with a failing fsync changed the earlier out.pvtc"
[[ -z $(temporaries out) ]] || fail "encode with a failing fsync left a temporary: $(temporaries out)"
# The shim is selective: the same encode elsewhere succeeds.
faulty "$pvtc" encode other.raw --raw-extent 16x16x16 --raw-steps 3 -o elsewhere.pvtc > /dev/null ||
  fail "the shim made an fsync outside its directory fail"

suite="$here/fault_suite.json"
"$pvtc" golden generate --suite "$suite" -o out/set > /dev/null
echo "an earlier image" > out/set/frame-raw-step0.png
cp -r out/set earlier-set
run_status rc faulty "$pvtc" golden generate --suite "$suite" -o out/set
[[ $rc == 4 ]] || { cat out.txt err.txt >&2; fail "golden generate with a failing fsync exited $rc, expected 4"; }
grep -q "frame-raw-step0.png: fsync failed: No space left on device" err.txt ||
  fail "golden generate: the message: $(cat err.txt)"
diff -r out/set earlier-set > /dev/null || fail "golden generate with a failing fsync changed the earlier set"
[[ -z $(temporaries out/set) && -z $(temporaries out) ]] ||
  fail "golden generate left a temporary: $(temporaries out/set) $(temporaries out)"

echo "failing fsync: encode and golden generate exit 4 naming the file, earlier files intact, no temporaries"
