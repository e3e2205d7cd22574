#!/usr/bin/env bash
# The inference inspector's screenshots (docs/screenshots): offscreen on the
# paper's example with a model trained on the bundled corpus, and the real
# window under Xvfb as a person uses it: the Inference tab, a hover over a
# variable (p(φ = true) and the features that fired), stepping back to the
# start and three steps forward (',' '.' keys).
# Usage: scripts/screenshots-inspector.sh [OUT_DIR]   (default docs/screenshots)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-docs/screenshots}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
build/bin/hdcg train assets/corpus/navigation --out "$tmp/model.json" >/dev/null
example=assets/corpus/navigation/paper_fig6.json
export HDCG_CONFIG_DIR="$tmp/cfg"
build/bin/hdcg-workbench --screenshot inference --out "$out/inference.png" --size 1300x800 --model "$tmp/model.json" --phrase 0.0.0 $example
run() {
  for i in $(seq 1 100); do xdotool getdisplaygeometry >/dev/null 2>&1 && break; sleep 0.1; done
  build/bin/hdcg-workbench --model "$tmp/model.json" --phrase 0.0.0 $example >"$tmp/log" 2>&1 &
  pid=$!
  wid=
  for i in $(seq 1 150); do wid=$(xdotool search --name "HDCG Workbench" 2>/dev/null | head -1 || true); [ -n "$wid" ] && break; sleep 0.2; done
  [ -n "$wid" ] || { echo "no window"; cat "$tmp/log"; exit 1; }
  xdotool windowmove "$wid" 0 0 windowsize "$wid" 1600 1000; sleep 2
  chord() { xdotool keydown "$1"; sleep 0.15; xdotool keyup "$1"; sleep 0.25; }
  # The Inference tab (centre area), then a hover over "the kitchen"'s region(r3).
  xdotool mousemove 570 47; sleep 0.4; xdotool click 1; sleep 3
  xdotool mousemove 744 198; sleep 0.8
  import -window root "$out/inference-xvfb.png"
  # Back to the start, three phrase steps forward.
  chord Home
  for i in 1 2 3; do chord period; done
  xdotool mousemove 1200 950; sleep 0.5
  import -window root "$out/inference-stepping-xvfb.png"
  kill $pid
}
xvfb-run -a -s "-screen 0 1600x1000x24" bash -c "$(declare -f run); out='$out' tmp='$tmp' example='$example' HDCG_CONFIG_DIR='$HDCG_CONFIG_DIR' run"
echo "wrote $out/{inference,inference-xvfb,inference-stepping-xvfb}.png"
