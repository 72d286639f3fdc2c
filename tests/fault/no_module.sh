#!/usr/bin/env bash
# A module that cannot be loaded (the LD_PRELOAD shim no_module.c refuses the dlopen of
# libpvtc_module_gl.so): every command that needs the gl module exits 5 (unsupported) naming it and the
# places it looked (pvtc gpuinfo: an abort, 134, once), and writes nothing; the commands that do not need it
# run as before, and so does the help of the GL commands, whose options pvtc holds itself (cli/gl_args.h).
# Usage: no_module.sh PATH/TO/pvtc FSYNC_SHIM NO_DIRECT_IO_SHIM GL_FAULTS_SHIM NO_MODULE_SHIM
source "$(dirname "$0")/lib.sh"
no_module=$(realpath "${5:?usage: no_module.sh PATH/TO/pvtc FSYNC_SHIM NO_DIRECT_IO_SHIM GL_FAULTS_SHIM NO_MODULE_SHIM}")
# A sanitized pvtc wants its runtime first in the library list; the shim only wraps dlopen and dlerror.
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}verify_asan_link_order=0"
without_gl() { env LD_PRELOAD="$no_module" PVTC_REFUSE_MODULE=libpvtc_module_gl.so "$@"; }

head -c $((8 * 8 * 8 * 3)) /dev/urandom > small.raw
"$pvtc" encode small.raw --raw-extent 8x8x8 --raw-steps 3 -o small.pvtc > /dev/null
for cmd in "gpuinfo" "probe --probe fp32" "play small.pvtc --frames 1" \
           "render small.pvtc --renderer gl -o gl.png" "conform --suite default --report rep"; do
  # shellcheck disable=SC2086  # the command's words
  run_status rc without_gl timeout 120 "$pvtc" $cmd
  [[ $rc == 5 ]] || { cat out.txt err.txt >&2; fail "pvtc $cmd without the gl module exited $rc, expected 5"; }
  grep -qF "needs the module libpvtc_module_gl.so, which could not be loaded" err.txt ||
    fail "pvtc $cmd: the message does not name the module: $(cat err.txt)"
  grep -qF "libpvtc_module_gl.so: refused by the test's LD_PRELOAD shim" err.txt ||
    fail "pvtc $cmd: the message does not say why the module did not load: $(cat err.txt)"
done
[[ ! -e gl.png && ! -e rep ]] || fail "a command that could not load the gl module wrote its output"
# The shim took effect only for the gl module: the commands without GL are unaffected.
run_status rc without_gl "$pvtc" render small.pvtc --renderer reference -o ref.png
[[ $rc == 0 && -s ref.png ]] || { cat err.txt >&2; fail "a reference render under the shim exited $rc"; }
run_status rc without_gl "$pvtc" --help
[[ $rc == 0 ]] && grep -q "gpuinfo" out.txt || fail "pvtc --help under the shim: $rc, $(cat out.txt err.txt)"
for cmd in play probe gpuinfo; do
  run_status rc without_gl "$pvtc" $cmd --help
  [[ $rc == 0 ]] && grep -q "^Usage: pvtc $cmd " out.txt || fail "pvtc $cmd --help under the shim: $rc, $(cat err.txt)"
done
echo "no_module: all checks passed"
