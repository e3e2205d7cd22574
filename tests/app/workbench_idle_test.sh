#!/usr/bin/env bash
# The real window under Xvfb, left idle: it must wait for events, not spin.
# Starts the workbench on the bundled corpus, lets it load and settle, then
# measures the CPU time it uses over 10 idle seconds (utime+stime from
# /proc/PID/stat) and fails above 0.5 s. Prints the figure.
# Usage: workbench_idle_test.sh WORKBENCH CORPUS [SECONDS] [LIMIT_CPU_SECONDS]
set -euo pipefail
bin=$1 corpus=$2 secs=${3:-10} limit=${4:-0.5}
export HDCG_CONFIG_DIR=$(mktemp -d)
log=$(mktemp)
for i in $(seq 1 100); do xdotool getdisplaygeometry >/dev/null 2>&1 && break; sleep 0.1; done
"$bin" "$corpus" >"$log" 2>&1 &
pid=$!
trap 'kill $pid 2>/dev/null || true' EXIT
wid=
for i in $(seq 1 150); do
  wid=$(xdotool search --name "HDCG Workbench" 2>/dev/null | head -1 || true)
  [ -n "$wid" ] && break
  kill -0 $pid 2>/dev/null || { echo "the workbench exited:"; cat "$log"; exit 1; }
  sleep 0.2
done
[ -n "$wid" ] || { echo "no window appeared"; cat "$log"; exit 1; }
# Move the pointer away from the window's widgets, let the corpus load and the frames settle.
xdotool mousemove 5 5 || true
sleep 3
ticks() { awk '{print $14 + $15}' /proc/$pid/stat; }
hz=$(getconf CLK_TCK)
a=$(ticks)
sleep "$secs"
b=$(ticks)
kill -0 $pid 2>/dev/null || { echo "the workbench exited while idle:"; cat "$log"; exit 1; }
cpu=$(awk -v a="$a" -v b="$b" -v hz="$hz" 'BEGIN { printf "%.2f", (b - a) / hz }')
echo "idle for ${secs} s: ${cpu} s of CPU (limit ${limit} s)"
awk -v c="$cpu" -v l="$limit" 'BEGIN { exit !(c < l) }' || { echo "FAIL: the idle window uses too much CPU"; exit 1; }
