#!/usr/bin/env bash
# The training and evaluation panels in the real window under Xvfb, as a person
# uses them: a generated corpus of 400 examples (so training lasts a few
# seconds), Train, a screenshot while the objective curve grows, then
# Evaluation > Evaluate and a screenshot of the table.
# Usage: scripts/screenshots-training.sh [OUT_DIR]   (default docs/screenshots)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-docs/screenshots}
tmp=$(mktemp -d)
build/bin/hdcg generate --regions 30 --seed 7 --examples 400 --worlds 8 --out "$tmp/corpus" >/dev/null
export HDCG_CONFIG_DIR="$tmp/cfg"
run() {
  for i in $(seq 1 100); do xdotool getdisplaygeometry >/dev/null 2>&1 && break; sleep 0.1; done
  build/bin/hdcg-workbench "$tmp/corpus" >"$tmp/log" 2>&1 &
  pid=$!
  trap 'kill $pid 2>/dev/null || true' EXIT
  wid=
  for i in $(seq 1 150); do wid=$(xdotool search --name "HDCG Workbench" 2>/dev/null | head -1 || true); [ -n "$wid" ] && break; sleep 0.2; done
  [ -n "$wid" ] || { echo "no window"; cat "$tmp/log"; exit 1; }
  xdotool windowmove "$wid" 0 0 windowsize "$wid" 1280 800; sleep 2
  # Give the bottom area more room: drag its splitter up.
  xdotool mousemove 607 433; sleep 0.2; xdotool mousedown 1; sleep 0.1
  for y in 400 350 300 260; do xdotool mousemove 607 $y; sleep 0.08; done
  xdotool mouseup 1; sleep 0.4
  # The Training tab, then Train (ImGui wants the pointer there before the click).
  xdotool mousemove 383 286; sleep 0.3; xdotool click 1; sleep 0.5
  xdotool mousemove 294 480; sleep 0.3; xdotool click 1; sleep 3
  import -window root "$out/training-live-xvfb.png"
  sleep 12
  # Evaluation > Evaluate (DCG and HDCG on the 400 examples).
  xdotool mousemove 457 286; sleep 0.3; xdotool click 1; sleep 0.5
  xdotool mousemove 300 310; sleep 0.3; xdotool click 1; sleep 8
  xdotool mousemove 1100 600; sleep 0.5
  import -window root "$out/evaluation-xvfb.png"
  kill $pid
}
export -f run 2>/dev/null || true
xvfb-run -a -s "-screen 0 1280x800x24" bash -c "$(declare -f run); out='$out' tmp='$tmp' run"
echo "wrote $out/training-live-xvfb.png and $out/evaluation-xvfb.png"
