#!/usr/bin/env bash
# ctest-labels: gl;window
# End to end: pvtc play --window under a virtual X server (Xvfb, one for the whole script). The window's screenshot of frame N equals
# the headless frame N byte for byte (raw and E-PVTC); real key events (xdotool) pause, step and quit;
# --window on without a display exits 5 saying what to install, --window auto falls back to headless.
# Without Xvfb or xdotool this test FAILS (the set-up, scripts/packages.txt, installs them).
set -euo pipefail
source "$(dirname "$0")/lib.sh" "$@"
for tool in Xvfb xdotool idiff; do
  command -v $tool > /dev/null ||
    { echo "FAIL: '$tool' is missing: apt-get install xvfb xdotool openimageio-tools (scripts/packages.txt)" >&2; exit 1; }
done
# Not xvfb-run -a: it does not wait for the server it stops, and a server still shutting down unlinks the
# socket of the next one that took the same display number (CI saw "Failed to open display :99" with two
# servers in a row). Xvfb -displayfd claims a free number itself and writes it once it accepts clients; the
# server is stopped and waited for on exit.
Xvfb -displayfd 3 -screen 0 640x480x24 -nolisten tcp 3> display.txt > xvfb.log 2>&1 &
xvfb_pid=$!
trap 'kill $xvfb_pid 2> /dev/null; wait $xvfb_pid 2> /dev/null; cd /; rm -rf "$dir"' EXIT
for i in $(seq 200); do
  [[ $(cat display.txt) == *[0-9] ]] && break
  kill -0 $xvfb_pid 2> /dev/null || fail "Xvfb did not start: $(cat xvfb.log)"
  sleep 0.05
done
export DISPLAY=:$(head -1 display.txt)
xdotool getdisplaygeometry > /dev/null 2>&1 || fail "Xvfb on $DISPLAY accepts no client: $(cat xvfb.log)"
in_x() { timeout 120 "$@"; }

"$pvtc" generate vortex --size 20x16x12 --steps 7 -o v.nrrd > /dev/null
"$pvtc" encode v.nrrd -f epvtc --quality fast --lzo fast -o v-epvtc.pvtc > /dev/null
"$pvtc" encode v.nrrd -f raw --lzo none -o v-raw.pvtc > /dev/null

# The window shows the headless frame: same step, same view, same pixels (alpha included).
for f in epvtc raw; do
  for n in 3 4; do
    "$pvtc" play v-$f.pvtc --size 48x40 --frames 6 --window off --screenshot h$n.png --screenshot-frame $n \
      > /dev/null 2>&1 || fail "headless screenshot $f frame $n"
  done
  in_x "$pvtc" play v-$f.pvtc --size 48x40 --frames 6 --window on --screenshot w4.png --screenshot-frame 4 \
    > out.txt 2> err.txt || { cat out.txt err.txt >&2; fail "window screenshot of $f"; }
  grep -q "a window on" err.txt || fail "no window was opened ($f): $(cat err.txt)"
  grep -q "controls: drag" err.txt || fail "the controls are not printed: $(cat err.txt)"
  grep -q "6 frames" out.txt || fail "window play of $f: $(cat out.txt)"
  # The test could not tell a wrong frame from a right one if neighbouring frames were alike.
  if idiff h3.png h4.png > /dev/null 2>&1; then fail "frames 3 and 4 of $f are identical"; fi
  idiff h4.png w4.png > idiff.txt 2>&1 || { cat idiff.txt >&2; fail "$f: the window's frame 4 differs from the headless one"; }
  cmp -s h4.png w4.png || fail "$f: the PNG files differ though idiff finds the pixels equal"
done

# Real key events: space pauses (the paused frame is shown again), two rights step forward, T renders the
# same frame with the next transfer function (the title names it), q quits.
cat > drive.sh <<'SH'
set -u
"$1" play v-epvtc.pvtc --size 48x40 --window on --json k.json > kout.txt 2> kerr.txt &
pid=$!
wid=
for i in $(seq 100); do
  wid=$(xdotool search --name "pvtc play" 2> /dev/null | head -1) && [[ -n $wid ]] && break
  sleep 0.1
done
[[ -n $wid ]] || { echo "no window appeared" >&2; kill $pid; exit 1; }
sleep 0.5
title() { xdotool getwindowname "$wid"; }
[[ $(title) == *vorticity* ]] || { echo "title without the transfer function: $(title)" >&2; exit 1; }
for k in space Right Right; do xdotool key --window "$wid" $k; sleep 0.4; done
[[ $(title) == *paused* ]] || { echo "title does not say paused: $(title)" >&2; exit 1; }
xdotool key --window "$wid" t; sleep 0.4
[[ $(title) != *vorticity* ]] || { echo "T did not change the transfer function: $(title)" >&2; exit 1; }
xdotool key --window "$wid" q
for i in $(seq 100); do kill -0 $pid 2> /dev/null || break; sleep 0.1; done
if kill -0 $pid 2> /dev/null; then echo "q did not quit the player" >&2; kill $pid; exit 1; fi
wait $pid
SH
in_x bash drive.sh "$pvtc" || { cat kerr.txt kout.txt >&2 || true; fail "key events"; }
python3 - <<'PY' || fail "key events: $(cat kerr.txt)"
import json
s = json.load(open("k.json"))
steps = [f["step"] for f in s["per_frame"]]
assert len(steps) >= 5, steps
a = steps[-5]
# The last frame played, again when paused, two steps forward (7 steps: wrapping), again for T.
assert steps[-5:] == [a, a, (a + 1) % 7, (a + 2) % 7, (a + 2) % 7], steps
PY

# No display: --window on is unsupported (exit 5) and says what to install; auto (the default) plays
# headless without a word about windows.
set +e
env -u DISPLAY -u WAYLAND_DISPLAY "$pvtc" play v-raw.pvtc --size 16x16 --window on > out.txt 2> err.txt
got=$?
set -e
[[ $got == 5 ]] || fail "--window on without a display exited $got: $(cat err.txt)"
grep -q "no display" err.txt && grep -q "xvfb" err.txt || fail "--window on without a display: $(cat err.txt)"
env -u DISPLAY -u WAYLAND_DISPLAY "$pvtc" play v-raw.pvtc --size 16x16 --window auto > out.txt 2> err.txt ||
  fail "--window auto without a display: $(cat err.txt)"
! grep -qi "window\|display" err.txt && grep -q "7 frames" out.txt || fail "--window auto: $(cat out.txt err.txt)"
env -u DISPLAY -u WAYLAND_DISPLAY "$pvtc" play v-raw.pvtc --size 16x16 > out.txt 2> err.txt ||
  fail "default --window without a display: $(cat err.txt)"
grep -q "7 frames" out.txt || fail "default --window without a display: $(cat out.txt err.txt)"
echo "play_window: all checks passed"
