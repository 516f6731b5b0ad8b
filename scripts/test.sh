#!/usr/bin/env bash
# Sets up everything needed and runs every test: formatting, then the whole
# ctest suite in the CI preset (warnings are errors).
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/deps.sh

echo "== format check (clang-format --dry-run --Werror)"
git ls-files -- '*.cpp' '*.h' | xargs clang-format --dry-run --Werror

echo "== configure and build (preset ci)"
cmake --preset ci
cmake --build --preset ci -j"$(nproc)"

echo "== tests"
ctest --preset ci -j"$(nproc)"
