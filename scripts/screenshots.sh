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
