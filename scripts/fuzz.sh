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

kinds=(skel pose bvh gltf limits)

cmake --preset fuzz >/dev/null
# Only the fuzz targets and the core they link: the rest of the product is
# compiled (warnings as errors) by the asan pass.
cmake --build --preset fuzz -j"$(nproc)" --target "${kinds[@]/#/fuzz_}"

# One target: its log in build/fuzz/fuzz_KIND.log, its findings in artifacts/.
run_one() {
    local kind=$1 work=build/fuzz/corpus/$1 log=build/fuzz/fuzz_$1.log
    mkdir -p "$work" build/fuzz/artifacts
    if ! build/fuzz/tests/fuzz/fuzz_$kind -max_total_time="$seconds" -timeout=10 \
        -rss_limit_mb=2048 -max_len=8192 -print_final_stats=1 \
        -artifact_prefix=build/fuzz/artifacts/ "$work" "tests/fuzz/corpus/$kind" >"$log" 2>&1; then
        tail -n 60 "$log" >&2
        echo "fuzz_$kind failed: the input is in build/fuzz/artifacts/ (full log: $log)" >&2
        return 1
    fi
    echo "== fuzz_$kind ran ${seconds}s: $(grep -E '^stat::number_of_executed_units' "$log" || true)"
}

# The targets side by side, one a core.
echo "== fuzzing ${kinds[*]}, ${seconds}s each, $(nproc) at a time"
failed=0
running=0
for kind in "${kinds[@]}"; do
    if ((running >= $(nproc))); then
        wait -n || failed=1
        running=$((running - 1))
    fi
    run_one "$kind" &
    running=$((running + 1))
done
while ((running > 0)); do
    wait -n || failed=1
    running=$((running - 1))
done
if ((failed)); then
    exit 1
fi
echo "fuzz: no crash, leak, timeout or out-of-memory"
