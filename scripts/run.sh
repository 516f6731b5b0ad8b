#!/usr/bin/env bash
# Sets up everything needed, builds, and runs the main job: shows the built-in
# default skeleton. (Until the window app exists, through skeleton-cli.)
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/deps.sh
cmake --preset default >/dev/null
cmake --build --preset default -j"$(nproc)"

cli=build/default/src/cli/skeleton-cli
"$cli" check
"$cli" dump
