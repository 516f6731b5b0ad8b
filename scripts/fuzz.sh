#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan) and runs each for a
# bounded time, starting from the seed corpus in tests/fuzz/corpus/. Fails on
# any crash, leak, timeout or out-of-memory; the input that did it is left in
# build/fuzz/artifacts/ - copy it into tests/fuzz/regressions/ so the normal
# suite replays it from then on.
#   scripts/fuzz.sh [SECONDS_PER_TARGET]   (default 60)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}

cmake --preset fuzz >/dev/null
# Only the fuzz targets and the core they link: the rest of the product is
# compiled (warnings as errors) by the ci and asan passes.
cmake --build --preset fuzz -j"$(nproc)" --target fuzz_skel fuzz_pose fuzz_bvh fuzz_limits

for kind in skel pose bvh limits; do
    work=build/fuzz/corpus/$kind
    mkdir -p "$work" build/fuzz/artifacts
    echo "== fuzz_$kind for ${seconds}s"
    log=build/fuzz/fuzz_$kind.log
    if ! build/fuzz/tests/fuzz/fuzz_$kind -max_total_time="$seconds" -timeout=10 \
        -rss_limit_mb=2048 -max_len=8192 -print_final_stats=1 \
        -artifact_prefix=build/fuzz/artifacts/ "$work" "tests/fuzz/corpus/$kind" >"$log" 2>&1; then
        tail -n 60 "$log" >&2
        echo "fuzz_$kind failed: the input is in build/fuzz/artifacts/ (full log: $log)" >&2
        exit 1
    fi
    grep -E '^(Done|stat::number_of_executed_units|stat::peak_rss_mb)' "$log" || true
done
echo "fuzz: no crash, leak, timeout or out-of-memory"
