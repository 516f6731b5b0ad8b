#!/usr/bin/env bash
# The window's own frame, panel shown: plays the CMU clip for five seconds in
# the real viewer under a private Xvfb (llvmpipe, as the headless frame) and
# prints its --frame-stats as JSON. Usage: viewer_frame.sh VIEWER FILE.bvh [FILE...]
# (several files: as many characters, all playing).
set -euo pipefail
viewer=$1
shift
display=":$((200 + RANDOM % 500))"
Xvfb "$display" -screen 0 1280x800x24 -nolisten tcp >/dev/null 2>&1 &
xvfb=$!
out=$(mktemp)
trap 'kill "$xvfb" 2>/dev/null; rm -f "$out"' EXIT
export DISPLAY=$display
for _ in $(seq 50); do xdotool getmouselocation >/dev/null 2>&1 && break; sleep 0.1; done
"$viewer" "$@" --frame-stats </dev/null >"$out" 2>/dev/null &
pid=$!
window=$(xdotool search --sync --name 'Hierarchical Skeleton' | head -1)
xdotool mousemove --window "$window" 1050 50 key space
sleep 5
xdotool key Escape
wait "$pid"
# "frame-stats: N frames, mean M ms, median D ms"
awk '/^frame-stats:/ {gsub(",", ""); print "{\"frames\": " $2 ", \"mean_ms\": " $5 ", \"median_ms\": " $8 "}"}' "$out"
