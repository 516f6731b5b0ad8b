#!/usr/bin/env bash
# Sets up everything needed and runs every test:
#   1. formatting (clang-format --dry-run --Werror)
#   2. the whole ctest suite with AddressSanitizer + UBSan (LeakSanitizer on),
#      the Xvfb window tests included, with warnings as errors; the
#      benchmarks are compiled in the same tree (they assert nothing there;
#      bench/run.sh runs them in a Release build)
#   3. each libFuzzer target for a bounded time
#
# Time: .ci/run (this script in a fresh clone) must take at most 15 minutes on
# 2 cores. So each check runs once, where it checks most:
#   - The suite runs once, under the sanitizers: a second pass in the plain
#     ci preset ran the same assertions without ASan and UBSan watching, and
#     cost a whole build. The ci preset stays for local work.
#   - The sanitizer build is -O1 -g1 (CMakePresets.json): ASan's recommended
#     level, with line tables for its reports; it compiles in half the time
#     of -O2 -g.
#   - The fuzzers run side by side, one a core, 20 s each; every seed and
#     every past crasher is still replayed, one test each, by
#     test_fuzz_corpus. The fuzz preset (clang) builds only the fuzz targets
#     and the core they link.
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

echo "== build and test with sanitizers (preset asan; the benchmarks built too)"
cmake --preset asan -DSKELETON_THREE_DIR="$three_dir" -DSKELETON_GLTF_VALIDATOR_DIR="$validator_dir" \
    -DSKELETON_BENCH=ON
cmake --build --preset asan -j"$jobs"
# ASan's stack frames are about three times a release build's: the deepest
# skeleton allowed (16,384 levels, about 4.5 MB of the 8 MB main-thread stack
# in a release build) needs more than 8 MB there, so this run gets 64 MB.
log=build/asan/ctest-output.txt
status=0
(ulimit -s 65536 && ctest --preset asan -j"$jobs" 2>&1 | tee "$log") || status=$?
if [ "$status" -ne 0 ]; then
    # LeakSanitizer's own stop-the-world tracer now and then crashes as a
    # process exits ("Tracer caught signal 11", google/sanitizers#1353): no
    # leak and no failed assertion. Only then are the failed tests run once
    # more, and they must pass; any other failure ends the run here.
    grep -q "LeakSanitizer has encountered a fatal error" "$log" || exit "$status"
    echo "== LeakSanitizer's tracer crashed: the failed tests once more"
    (ulimit -s 65536 && ctest --preset asan --rerun-failed)
fi

echo "== fuzzing"
bash scripts/fuzz.sh "${SKELETON_FUZZ_SECONDS:-20}"
