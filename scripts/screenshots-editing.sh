#!/usr/bin/env bash
# Remakes the screenshots of editing motion (issue 41) from a real window
# under a private Xvfb: a range edit on the CMU clip before and after, at a
# frame in the middle of the range other than the one edited, and the
# timeline with keys. Open every image and look at it before committing.
# BUILD=build/ci by default (any preset's folder with the `skeleton` target).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${BUILD:-build/ci}
cmake --build "$build" -j2 --target skeleton >/dev/null
viewer=$build/src/app/skeleton
mkdir -p screenshots

exec 3< <(Xvfb -displayfd 1 -screen 0 1280x1024x24 -nolisten tcp 2>/dev/null)
xvfb_pid=$!
read -r display <&3
export DISPLAY=":$display"
log=$(mktemp)
fifo=$(mktemp -u)
mkfifo "$fifo"
viewer_pid=
cleanup() {
    [ -n "$viewer_pid" ] && kill "$viewer_pid" 2>/dev/null
    kill "$xvfb_pid" 2>/dev/null
    rm -f "$fifo" "$log"
}
trap cleanup EXIT

# Starts the viewer on $1 (its UI trace into $log), and finds its window.
open() {
    [ -n "$viewer_pid" ] && kill "$viewer_pid" 2>/dev/null && wait "$viewer_pid" 2>/dev/null || true
    : >"$log"
    SKELETON_TRACE_UI=1 "$viewer" "$1" <"$fifo" >"$log" 2>&1 &
    viewer_pid=$!
    exec 4>"$fifo"
    window=$(xdotool search --sync --name 'Hierarchical Skeleton' | head -1)
    sleep 1
    xdotool mousemove --window "$window" 700 300
}
# The centre of a traced panel widget: "x y".
widget() {
    grep "^ui: $1 " "$log" | tail -1 | awk '{print int($3 + $5 / 2), int($4 + $6 / 2)}'
}
keys() { for k in "$@"; do xdotool key "$k"; sleep 0.1; done; }
frame() { grep '^state: frame ' "$log" | tail -1 | awk '{print $3}'; }
seek() {  # frame: from where the player is, ten and one at a time
    local want=$1 now
    now=$(frame)
    while [ "$now" -lt "$want" ]; do
        if [ $((want - now)) -ge 10 ]; then keys shift+Right; else keys Right; fi
        now=$(frame)
    done
    while [ "$now" -gt "$want" ]; do
        if [ $((now - want)) -ge 10 ]; then keys shift+Left; else keys Left; fi
        now=$(frame)
    done
}

# 1. A range edit: the clip at frame M, a range marked around it with
# Shift-drag on the timeline, the pose reset at another frame of the range;
# frame M again shows the edit, eased in from the range's start.
open tests/data/bvh/cmu_01_01_zyx.bvh
read -r sx sy < <(widget frame-slider)
xdotool mousemove --window "$window" $((sx - 50)) "$sy" sleep 0.1 keydown Shift_L mousedown 1 \
    sleep 0.1 mousemove --window "$window" $((sx - 40)) "$sy" sleep 0.1 \
    mousemove --window "$window" $((sx - 20)) "$sy" sleep 0.1 mouseup 1 keyup Shift_L
sleep 0.3
range=$(grep 'Edits go into frames' "$log" | tail -1)
first=$(echo "$range" | awk '{print $5}')
last=$(echo "$range" | awk '{print $7}')
middle=$(((first + last) / 2))
xdotool mousemove --window "$window" 700 300
keys g
seek "$middle"
sleep 0.3
import -window "$window" screenshots/range-edit-before.png
seek $((first + 20))
keys 0
seek "$middle"
sleep 0.3
import -window "$window" screenshots/range-edit-after.png
echo "range $first..$last, edited at $((first + 20)), shown at $middle"

# 2. Keys: the built-in figure posed and keyed at frames 0, 20 and 40, the
# Edit motion section open, paused a quarter of the way from the second key to the third.
open data/human.skel
pose() { echo "$1" >&4; sleep 0.3; }
keys c
pose "3 0 0 -60"
keys k
seek 20
keys c
pose "joint3 0 0 30"
keys c
pose "joint9 0 0 -70"
keys k
seek 40
keys c
pose "joint3 0 0 -30"
keys c
pose "joint9 0 0 60"
keys k
read -r hx hy < <(widget edit-motion)
xdotool mousemove --window "$window" "$hx" "$hy" sleep 0.1 mousedown 1 sleep 0.1 mouseup 1
xdotool mousemove --window "$window" 700 300
seek 25
sleep 0.3
import -window "$window" screenshots/timeline-keys.png
echo "screenshots/range-edit-before.png screenshots/range-edit-after.png screenshots/timeline-keys.png"
