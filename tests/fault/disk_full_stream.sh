#!/usr/bin/env bash
# A disk that fills during the streamed commands (issue 27 item 7): `pvtc encode` of a streamed float NRRD
# (range pass, then a step at a time), `pvtc encode --part`, `pvtc merge` and `pvtc import`. Each exits 4
# naming its output and "No space left on device", leaves no temporary, and an earlier file of that name is
# byte-identical afterwards. The disk is the LD_PRELOAD shim disk_full.c (ENOSPC once the files under disk/
# pass the free space, after a short write), not RLIMIT_FSIZE as in disk_full.sh: the errno a user
# meets, and one budget for all files. Usage: disk_full_stream.sh PATH/TO/pvtc ... PATH/TO/libpvtc_disk_full.so
source "$(dirname "$0")/lib.sh"
full_shim=$(realpath "${6:?usage: disk_full_stream.sh PVTC FSYNC_SHIM DIRECT_SHIM GL_FAULTS NO_MODULE DISK_FULL}")
mkdir disk  # the full disk: the outputs only (the commands' stdout and stderr go beside it)
disk=$(pwd -P)/disk
# Under ASan the shim is preloaded before the sanitizer runtime; it interposes two libc calls only.
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}verify_asan_link_order=0"

# with_full_disk KB command...: the command with KB KiB free under this directory.
with_full_disk() {
  local kb=$1; shift
  env PVTC_FAULT_FULL_DIR="$disk" PVTC_FAULT_FULL_KB="$kb" LD_PRELOAD="$full_shim" "$@"
}

# expect_full NAME command...: the command on a disk with 16 KiB free fails as a full disk should, for disk/NAME.
expect_full() {
  local base=$1 name=disk/$1 rc; shift
  cp "$name" "earlier-$base"
  run_status rc with_full_disk 16 "$@"
  [[ $rc == 4 ]] || { cat out.txt err.txt >&2; fail "'$*' on a full disk exited $rc, expected 4"; }
  grep -q "$name" err.txt || fail "'$*': the message does not name $name: $(cat err.txt)"
  grep -q "No space left on device" err.txt || fail "'$*': the message does not give the cause: $(cat err.txt)"
  cmp -s "$name" "earlier-$base" || fail "'$*' on a full disk changed the earlier $name"
  [[ -z $(temporaries disk) ]] || fail "'$*' left a temporary: $(temporaries disk)"
}

"$pvtc" generate vortex --size 40x36x20 --steps 10 --float -o v.nrrd > /dev/null
"$pvtc" generate vortex --size 8x8x8 --steps 3 -o small.nrrd > /dev/null
# The disk is not full for a small write: the shim lets 16 KiB through.
with_full_disk 16 "$pvtc" encode small.nrrd -f raw -o disk/out.pvtc > /dev/null ||
  fail "a 2 KiB encode under the shim failed"
for k in 1 2 3; do "$pvtc" encode v.nrrd -f epvtc --part "$k/3" -o "disk/p$k.part" > /dev/null; done
"$pvtc" import small.nrrd -o disk/out.nrrd > /dev/null

expect_full out.pvtc "$pvtc" encode v.nrrd -f epvtc -o disk/out.pvtc
expect_full p2.part "$pvtc" encode v.nrrd -f epvtc --part 2/3 -o disk/p2.part
expect_full out.pvtc "$pvtc" merge disk/p1.part disk/p2.part disk/p3.part -o disk/out.pvtc
expect_full out.nrrd "$pvtc" import v.nrrd -o disk/out.nrrd
"$pvtc" verify disk/out.pvtc > /dev/null || fail "the earlier out.pvtc no longer verifies"
"$pvtc" merge disk/p1.part disk/p2.part disk/p3.part -o merged.pvtc > /dev/null || fail "the earlier parts no longer merge"

echo "full disk (ENOSPC): streamed encode, --part, merge and import exit 4 naming the file, earlier files intact"
