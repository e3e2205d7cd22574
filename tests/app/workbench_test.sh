#!/usr/bin/env bash
# The real window under Xvfb, driven with xdotool as a person would: open an
# example, add a region with the region tool, grab a screenshot, check that
# Ctrl+Q now asks (an unsaved change), Escape, undo it with Ctrl+Z, redo with
# Ctrl+Y, undo again and quit with Ctrl+Q, which quits at once because
# nothing is left unsaved.
# Usage: workbench_test.sh WORKBENCH CORPUS OUT_PNG
set -euo pipefail
bin=$1 corpus=$2 out=$3
export HDCG_CONFIG_DIR=$(mktemp -d)
log=$(mktemp)
# Wait for the X server to answer before starting the program.
for i in $(seq 1 100); do xdotool getdisplaygeometry >/dev/null 2>&1 && break; sleep 0.1; done
pid=
wid=
trap '[ -n "$pid" ] && kill $pid 2>/dev/null || true' EXIT
# A program that could not reach the display in time is started again (at most 3 times).
for attempt in 1 2 3; do
  "$bin" "$corpus" >"$log" 2>&1 &
  pid=$!
  for i in $(seq 1 150); do
    wid=$(xdotool search --name "HDCG Workbench" 2>/dev/null | head -1 || true)
    [ -n "$wid" ] && break
    kill -0 $pid 2>/dev/null || break
    sleep 0.2
  done
  [ -n "$wid" ] && break
  echo "attempt $attempt: no window; the program said:"; cat "$log"
  kill $pid 2>/dev/null || true
  sleep 1
done
[ -n "$wid" ] || { echo "no window appeared"; exit 1; }
xdotool windowmove "$wid" 0 0 windowsize "$wid" 1280 800 || true
sleep 2
# Open the third example of the list (rows start under the filter and the header).
xdotool mousemove 120 166 click 1
sleep 0.4
# Region tool (toolbar), then drag on an empty part of the map (top right).
xdotool mousemove 482 66 click 1
sleep 0.2
xdotool mousemove 860 100; sleep 0.15
xdotool mousedown 1; sleep 0.15
for p in "875 115" "890 130" "910 150" "930 170"; do xdotool mousemove $p; sleep 0.1; done
xdotool mouseup 1; sleep 0.2
# Move off the map so the screenshot shows the new region's label unobstructed.
xdotool mousemove 1000 600; sleep 0.5
import -window root "$out"
# Held chords (keydown, a pause, keyup), as a person presses them.
chord() { xdotool keydown "$1"; sleep 0.15; xdotool keyup "$1"; sleep 0.25; }
# The new region is an unsaved change: Ctrl+Q asks instead of quitting.
chord ctrl+q
sleep 0.5
if ! kill -0 $pid 2>/dev/null; then echo "the workbench quit with an unsaved region (the drag added nothing?)"; cat "$log"; exit 1; fi
chord Escape
# Undo, redo, undo again: nothing unsaved, so Ctrl+Q quits without asking. Quick chords this time, as
# `xdotool key` sends them (press and release at once, between two frames): the workbench holds a release
# back until the frame that saw the press is drawn, so none is lost (a fresh-eyes trial lost Ctrl+N so).
quick() { xdotool key "$1"; sleep 0.3; }
quick ctrl+z
quick ctrl+y
quick ctrl+z
quick ctrl+q
for i in $(seq 1 300); do
  kill -0 $pid 2>/dev/null || break
  sleep 0.1
done
if kill -0 $pid 2>/dev/null; then echo "the workbench did not quit"; cat "$log"; exit 1; fi
wait $pid
code=$?
trap - EXIT
[ -s "$out" ] || { echo "no screenshot"; exit 1; }
echo "window test ok: screenshot $out, exit $code"
exit $code
