#!/usr/bin/env bash
# A file system without direct reads, through the LD_PRELOAD shim no_direct_io.c (every O_DIRECT open
# fails with EINVAL): `pvtc play --io direct` exits 5 (unsupported) naming the file and the problem, and
# plays nothing; the same play with cached reads, under the same shim, succeeds.
# Usage: no_direct_io.sh PATH/TO/pvtc PATH/TO/libpvtc_fail_fsync.so PATH/TO/libpvtc_no_direct_io.so
# ctest-labels: gl
source "$(dirname "$0")/lib.sh"
no_direct=${3:?usage: no_direct_io.sh PATH/TO/pvtc FSYNC_SHIM NO_DIRECT_IO_SHIM}
no_direct=$(realpath "$no_direct")
# A sanitized pvtc wants its runtime first in the library list; the shim only wraps open.
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}verify_asan_link_order=0:detect_leaks=0"
refusing() { env LD_PRELOAD="$no_direct" "$@"; }

head -c $((8 * 8 * 8 * 3)) /dev/urandom > small.raw
"$pvtc" encode small.raw --raw-extent 8x8x8 --raw-steps 3 -o small.pvtc > /dev/null
run_status rc refusing "$pvtc" play small.pvtc --no-render --io direct --window off
[[ $rc == 5 ]] || { cat out.txt err.txt >&2; fail "play --io direct without O_DIRECT exited $rc, expected 5"; }
grep -qF "small.pvtc: direct reads (O_DIRECT) are not supported by the file system it is on" err.txt ||
  fail "the message: $(cat err.txt)"
[[ ! -s out.txt ]] || fail "play --io direct printed statistics without playing: $(cat out.txt)"
# The shim refuses O_DIRECT only: cached reads play.
run_status rc refusing "$pvtc" play small.pvtc --no-render --io cached --window off
[[ $rc == 0 ]] || { cat out.txt err.txt >&2; fail "play --io cached under the shim exited $rc"; }
grep -q "3 frames (1 uploads)" out.txt || fail "play --io cached under the shim: $(cat out.txt)"
echo "no_direct_io: all checks passed"
