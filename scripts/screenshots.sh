#!/usr/bin/env bash
# Renders screenshots/: each data/ model before and after changing joint
# angles (the assignment's Figure 1 pairs), headless with skeleton-cli.
# Open every image and look at it before committing.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset default >/dev/null
cmake --build --preset default -j"$(nproc)" --target skeleton-cli
cli=build/default/src/cli/skeleton-cli
mkdir -p screenshots

shot() {  # name skel pose [render options...]
    local name=$1 skel=$2 pose=$3
    shift 3
    "$cli" render "data/$skel" -o "screenshots/$name-before.png" "$@"
    "$cli" render "data/$skel" --pose "data/poses/$pose" -o "screenshots/$name-after.png" "$@"
}

shot human human.skel human-kick.pose
shot human-wave human.skel human-wave.pose --rotate 0,-35,0
shot quadruped quadruped.skel quadruped-sit.pose --zoom 1.3
shot hand hand.skel hand-fist.pose --zoom 1.5 --rotate 0,-30,0
shot snake snake.skel snake-coil.pose
# Pictures of a motion: a strobe spread along x, and footprints with the toes' trails.
cmu=tests/data/bvh/cmu_01_01_zyx.bvh
"$cli" render "$cmu" --strobe 1400:1640:40 --spread 14 --rotate 12,-20,0 --zoom 1.7 --pan 0,0.25 \
    -o screenshots/strobe.png
"$cli" render "$cmu" --frame 1500 --contacts --trail LeftToeBase_End,RightToeBase_End:3 \
    --rotate 45,0,0 -o screenshots/footprints.png
# screenshots/onion-trails.png is the window's view ('s'), taken by hand: the CMU clip at
# frame 1500, Onion skin every 20 frames (3 before, 3 after), Trail: End Sites, side view ('3').
# Two clips at once (issue 37): side by side, and overlaid where they walk.
clips="tests/data/bvh/cmu_01_01_zyx.bvh tests/data/bvh/walk01_zxy.bvh"
"$cli" render $clips --layout row --time 1 --rotate 10,-20,0 -o screenshots/scene-row.png
"$cli" render $clips --layout overlay --time 0.5 --rotate 0,-30,0 -o screenshots/scene-overlay.png

# A real window under a private Xvfb, for the README: the panel in use, and
# the posed figure turned by a mouse drag, captured from the X server.
exec 3< <(Xvfb -displayfd 1 -screen 0 1280x1024x24 -nolisten tcp 2>/dev/null)
xvfb_pid=$!
read -r display <&3
export DISPLAY=":$display"
cmake --build --preset default -j"$(nproc)" --target skeleton
mkfifo "${tmp_fifo:=$(mktemp -u)}"
build/default/src/app/skeleton data/human.skel --pose data/poses/human-wave.pose <"$tmp_fifo" >/dev/null &
viewer_pid=$!
exec 4>"$tmp_fifo"
trap 'kill $viewer_pid $xvfb_pid 2>/dev/null; rm -f "$tmp_fifo"' EXIT
window=$(xdotool search --sync --name 'Hierarchical Skeleton' | head -1)
sleep 0.5
# The panel in use: the right shoulder (joint 9) clicked, so its sliders show.
xdotool mousemove --window "$window" 346 260 sleep 0.1 mousedown 1 sleep 0.1 mouseup 1
sleep 0.2
xdotool mousemove --window "$window" 600 500
sleep 0.5
import -window "$window" screenshots/panel.png
echo "screenshots/panel.png"
# The view alone (Shift+H hides the panel), turned by a mouse drag.
xdotool keydown shift+h sleep 0.1 keyup shift+h
xdotool mousemove --window "$window" 400 300 mousedown 1 \
    mousemove --window "$window" 440 310 mousemove --window "$window" 470 320 mouseup 1
sleep 0.5
import -window "$window" screenshots/window.png
echo "screenshots/window.png"
