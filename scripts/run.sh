#!/usr/bin/env bash
# Sets up everything needed, builds, and runs the main job: the viewer on the
# built-in human figure. With no display it says so and renders the same
# figure headless to a PNG instead, printing its path.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/deps.sh
cmake --preset default >/dev/null
cmake --build --preset default -j"$(nproc)"

bin=build/default/src
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
    exec "$bin/app/skeleton" --builtin
fi
echo "run: no display (DISPLAY is not set): rendering the built-in figure headless instead."
"$bin/cli/skeleton-cli" render -o build/default/skeleton.png
echo "run: open $(pwd)/build/default/skeleton.png to see it"
