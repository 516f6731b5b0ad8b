#!/usr/bin/env bash
# Sets up everything needed and runs every test:
#   1. formatting (clang-format --dry-run --Werror)
#   2. the whole ctest suite in the CI preset (warnings are errors)
#   3. the whole suite again with AddressSanitizer + UBSan (LeakSanitizer on),
#      the Xvfb window tests included
#   4. a build of the benchmarks, warnings as errors (bench/run.sh runs them;
#      they assert nothing)
#   5. each libFuzzer target for a bounded time
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/deps.sh
jobs=$(nproc)

# three.js from npm, outside the source tree: its BVHLoader reads what
# convert writes (test_cli_bvh). The version is pinned.
three_dir=$(bash scripts/three.sh)

echo "== format check (clang-format --dry-run --Werror)"
git ls-files -- '*.cpp' '*.h' | xargs clang-format --dry-run --Werror

echo "== build and test (preset ci)"
cmake --preset ci -DSKELETON_THREE_DIR="$three_dir"
cmake --build --preset ci -j"$jobs"
ctest --preset ci -j"$jobs"

echo "== build and test with sanitizers (preset asan)"
cmake --preset asan -DSKELETON_THREE_DIR="$three_dir"
cmake --build --preset asan -j"$jobs"
# ASan's stack frames are about three times a release build's: the deepest
# skeleton allowed (16,384 levels, about 4.5 MB of the 8 MB main-thread stack
# in a release build) needs more than 8 MB there, so this run gets 64 MB.
(ulimit -s 65536 && ctest --preset asan -j"$jobs")

echo "== benchmarks build (run them with bench/run.sh)"
# Warnings are errors here as in the ci preset. The bench preset itself
# leaves them warnings, for builds with other compilers; the option stays in
# build/bench's cache, so bench/run.sh then builds the same way.
cmake --preset bench -DSKELETON_WERROR=ON
cmake --build --preset bench -j"$jobs"

echo "== fuzzing"
bash scripts/fuzz.sh "${SKELETON_FUZZ_SECONDS:-45}"
