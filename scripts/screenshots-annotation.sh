#!/usr/bin/env bash
# The annotator's screenshots (docs/screenshots): the Annotation and Parse tree
# panels offscreen on the paper's example with a model's suggestions, and the
# real window under Xvfb as a person uses it: New example (Ctrl+N), type an
# instruction, Enter, tick a constituent by keyboard, the shortcut sheet (F1).
# Usage: scripts/screenshots-annotation.sh [OUT_DIR]   (default docs/screenshots)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-docs/screenshots}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
build/bin/hdcg train assets/corpus/navigation --out "$tmp/model.json" >/dev/null
example=assets/corpus/navigation/paper_fig6.json
export HDCG_CONFIG_DIR="$tmp/cfg"
for p in annotation tree; do
  build/bin/hdcg-workbench --screenshot $p --out "$out/$p.png" --size 900x700 --model "$tmp/model.json" --phrase 0.0.0 $example
done
build/bin/hdcg-workbench --screenshot all --out "$out/annotator-all.png" --size 1600x1000 --model "$tmp/model.json" --phrase 0.0.0 $example
run() {
  for i in $(seq 1 100); do xdotool getdisplaygeometry >/dev/null 2>&1 && break; sleep 0.1; done
  build/bin/hdcg-workbench --model "$tmp/model.json" $example >"$tmp/log" 2>&1 &
  pid=$!
  wid=
  for i in $(seq 1 150); do wid=$(xdotool search --name "HDCG Workbench" 2>/dev/null | head -1 || true); [ -n "$wid" ] && break; sleep 0.2; done
  [ -n "$wid" ] || { echo "no window"; cat "$tmp/log"; exit 1; }
  xdotool windowmove "$wid" 0 0 windowsize "$wid" 1280 800; sleep 2
  # ImGui 1.86 polls key state once a frame: hold each chord across frames.
  chord() { xdotool keydown "$1"; sleep 0.15; xdotool keyup "$1"; sleep 0.25; }
  chord ctrl+n; sleep 0.5
  # The instruction field (Parse tree panel), then the Annotation panel's list.
  xdotool mousemove 670 484; sleep 0.3; xdotool click 1; sleep 0.3
  xdotool type --delay 40 "walk over to the office near the lobby"; sleep 0.3
  chord Return; sleep 2
  xdotool mousemove 1100 640; sleep 0.3; xdotool click 1; sleep 0.3
  chord Home; chord Down; chord Right
  for i in 1 2 3; do chord j; done
  chord space; sleep 0.5
  xdotool mousemove 1100 470; sleep 0.6
  import -window root "$out/annotation-xvfb.png"
  chord F1; sleep 0.8
  import -window root "$out/shortcuts-xvfb.png"
  chord Escape
  kill $pid
}
xvfb-run -a -s "-screen 0 1280x800x24" bash -c "$(declare -f run); out='$out' tmp='$tmp' example='$example' HDCG_CONFIG_DIR='$HDCG_CONFIG_DIR' run"
echo "wrote $out/{annotation,tree,annotator-all,annotation-xvfb,shortcuts-xvfb}.png"
