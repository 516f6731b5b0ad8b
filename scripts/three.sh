#!/usr/bin/env bash
# three.js from npm, outside the source tree, for the tests (test_cli_bvh:
# its BVHLoader reads what convert writes) and the benchmarks (bench/run.sh:
# the BVH load's peer). Installs the pinned version if it is not there yet,
# then prints the folder that holds node_modules/three.
set -euo pipefail
three_dir=${SKELETON_THREE_DIR:-${XDG_CACHE_HOME:-$HOME/.cache}/skeleton-three}
if [ ! -f "$three_dir/node_modules/three/examples/jsm/loaders/BVHLoader.js" ]; then
    echo "== installing three.js 0.160.0 from npm into $three_dir" >&2
    npm install --prefix "$three_dir" --no-audit --no-fund --silent three@0.160.0 >&2
fi
echo "$three_dir"
