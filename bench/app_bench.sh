#!/usr/bin/env bash
# app_bench.sh: the posing window under Xvfb (llvmpipe) at 1600x900 with the human rig.
#   1. time from start to the first frame drawn (the app reports it: POSEKIT_REPORT_STARTUP)
#   2. ms per frame while a DOF is edited every frame (a scripted drag: 300 `set` lines, one a
#      frame, each running FK and redrawing the window, as a slider drag does)
#   3. CPU used while the window sits idle for 10 s (it should be near zero: it waits for events)
# usage: bench/app_bench.sh [POSEKIT_BINARY]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
posekit=${1:-$root/build/release/app/posekit}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export POSEKIT_CONFIG_DIR=$work/config
xvfb="xvfb-run -a -s -screen\ 0\ 1600x900x24"

echo "== start to first frame (5 runs)"
printf 'quit\n' > "$work/quit.txt"
for i in 1 2 3 4 5; do
  POSEKIT_REPORT_STARTUP=1 xvfb-run -a -s "-screen 0 1600x900x24" "$posekit" --script "$work/quit.txt" 2>&1 | grep "first frame"
done

echo "== ms per frame while a slider is dragged (300 frames, upper_arm_l.rz swept)"
{
  echo "wait 5"
  echo "select upper_arm_l"
  for i in $(seq 0 299); do echo "set upper_arm_l.rz $(( (i % 120) - 60 ))"; done
  echo "quit"
} > "$work/drag.txt"
POSEKIT_REPORT_FRAMES=1 xvfb-run -a -s "-screen 0 1600x900x24" "$posekit" --script "$work/drag.txt" 2>&1 | grep frames

echo "== CPU while idle (10 s after a 3 s start)"
xvfb-run -a -s "-screen 0 1600x900x24" "$posekit" > /dev/null 2>&1 &
runner=$!
sleep 3
pid=$(pgrep -n -x posekit)
ticks() { awk '{print $14 + $15}' "/proc/$1/stat"; }
before=$(ticks "$pid")
sleep 10
after=$(ticks "$pid")
hz=$(getconf CLK_TCK)
kill "$pid" 2>/dev/null || true
wait "$runner" 2>/dev/null || true
awk -v b="$before" -v a="$after" -v hz="$hz" 'BEGIN { printf "idle CPU: %.2f%% of one core (%d ticks in 10 s)\n", 100 * (a - b) / hz / 10, a - b }'
