#!/usr/bin/env bash
# No usable GL context: EGL without a vendor library, Mesa without its driver, a device index that does not
# exist. pvtc probe, render, play and gpuinfo must say what is missing and exit 5 (unsupported), or 64 for a
# device index beyond the list (docs/gpu.md: the index is a bad argument), never crash (134/139) or hang.
# Usage: no_gl.sh PATH/TO/pvtc
# ctest-labels: gl
source "$(dirname "$0")/lib.sh"

head -c $((8 * 8 * 8 * 3)) /dev/urandom > small.raw
"$pvtc" encode small.raw --raw-extent 8x8x8 --raw-steps 3 -o small.pvtc > /dev/null
commands=("probe --probe fp32" "render small.pvtc -o out.png" "play small.pvtc --frames 1" "gpuinfo")

# expect ENV WANT-STATUS WANT-TEXT: every command under ENV (VAR=VALUE) exits WANT-STATUS saying WANT-TEXT.
expect() {
  local envv=$1 want=$2 text=$3 cmd rc
  for cmd in "${commands[@]}"; do
    # shellcheck disable=SC2086  # the command's words
    run_status rc env "$envv" timeout 120 "$pvtc" $cmd
    [[ $rc == "$want" ]] || { cat out.txt err.txt >&2; fail "$envv pvtc $cmd exited $rc, expected $want"; }
    grep -qF "$text" err.txt || fail "$envv pvtc $cmd: the message lacks '$text': $(cat err.txt)"
  done
  [[ ! -e out.png ]] || fail "$envv: render wrote an image without a context"
}

# glvnd finds no EGL vendor library: no Mesa at all.
expect __EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json 5 "EGL has no surfaceless platform"
expect __EGL_VENDOR_LIBRARY_DIRS=/nonexistent 5 "install Mesa's EGL and drivers"
# Mesa's EGL is there but cannot load its driver (swrast_dri.so) or the Gallium driver named.
expect LIBGL_DRIVERS_PATH=/nonexistent 5 "eglInitialize(surfaceless) failed: EGL_NOT_INITIALIZED"
# Under the sanitizers (scripts/run-sanitizers.sh), leak checking is off for this case only: Mesa 22.3's DRI
# driver leaks about 6 KiB when it cannot create a screen and unloads itself inside eglInitialize, before
# anything could name or pin it (docs/robustness.md). Memory errors and undefined behaviour are still checked.
ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0" expect GALLIUM_DRIVER=nonexistent 5 "eglInitialize(surfaceless) failed"
# No vendor library and a device asked for: the devices cannot even be listed.
commands=("probe --probe fp32 --device 0" "render small.pvtc -o out.png --device 0" "play small.pvtc --frames 1 --device 0")
expect __EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json 5 "EGL cannot enumerate devices"
# A device index beyond the list, with the driver present: a usage error naming the index and the count.
commands=("probe --probe fp32 --device 99" "render small.pvtc -o out.png --device 99" "play small.pvtc --frames 1 --device 99")
expect PVTC_UNUSED=1 64 "EGL device 99 does not exist"

echo "no GL context: every command names what is missing and exits 5 (64 for a device index beyond the list)"
