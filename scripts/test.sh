#!/usr/bin/env bash
# Sets up everything needed and runs every test:
#   1. formatting (clang-format --dry-run --Werror)
#   2. the ctest suite in the CI preset (warnings are errors), with the
#      benchmarks built in the same tree (they assert nothing; bench/run.sh
#      runs them)
#   3. the whole suite with AddressSanitizer + UBSan (LeakSanitizer on), the
#      Xvfb window tests included
#   4. each libFuzzer target for a bounded time
#
# Time: .ci/run (this script in a fresh clone) must take at most 15 minutes on
# 2 cores; it took 15.7-16.3. So each check runs once, where it checks most,
# and nothing is built twice in the same way:
#   - The window end-to-end tests (label e2e) and the 16384x16384 render
#     (CliRender.TheLargestSizeRenders, one test of test_cli, so named: a
#     label marks a whole test program) run in the sanitizer pass only. Their
#     assertions are the same in both builds, and only there do ASan and UBSan
#     watch the window code and the tiled render, which no other test drives.
#     The ci pass runs every other test: units, CLI, goldens, fuzz corpus.
#   - The benchmarks are compiled in the ci tree (SKELETON_BENCH=ON, warnings
#     as errors), not in a Release tree of their own, which built the whole
#     product a third time only to link them.
#   - Each fuzzer runs 30 s (it was 45 s); every seed and every past crasher is
#     still replayed, one test each, by test_fuzz_corpus in both passes.
#   - The fuzz preset (clang) builds only the three fuzz targets and the core
#     they link, not the whole product a third time.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/deps.sh
jobs=$(nproc)

# three.js from npm, outside the source tree: its BVHLoader reads what
# convert writes (test_cli_bvh). The version is pinned.
three_dir=$(bash scripts/three.sh)
# The Khronos glTF Validator from npm, the same way: it checks what convert
# writes as glTF (test_cli_gltf). The version is pinned.
validator_dir=$(bash scripts/gltf-validator.sh)

echo "== format check (clang-format --dry-run --Werror)"
git ls-files -- '*.cpp' '*.h' | xargs clang-format --dry-run --Werror

echo "== build and test (preset ci; the benchmarks built too)"
# Warnings are errors in the benchmarks as in the rest of this tree. The bench
# preset leaves them warnings, for builds with other compilers.
cmake --preset ci -DSKELETON_THREE_DIR="$three_dir" -DSKELETON_GLTF_VALIDATOR_DIR="$validator_dir" \
    -DSKELETON_BENCH=ON
cmake --build --preset ci -j"$jobs"
ctest --preset ci -j"$jobs" -LE '^e2e$' -E '^CliRender\.TheLargestSizeRenders$'

echo "== build and test with sanitizers (preset asan)"
cmake --preset asan -DSKELETON_THREE_DIR="$three_dir" -DSKELETON_GLTF_VALIDATOR_DIR="$validator_dir"
cmake --build --preset asan -j"$jobs"
# ASan's stack frames are about three times a release build's: the deepest
# skeleton allowed (16,384 levels, about 4.5 MB of the 8 MB main-thread stack
# in a release build) needs more than 8 MB there, so this run gets 64 MB.
(ulimit -s 65536 && ctest --preset asan -j"$jobs")

echo "== fuzzing"
bash scripts/fuzz.sh "${SKELETON_FUZZ_SECONDS:-30}"
