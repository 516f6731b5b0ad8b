#!/usr/bin/env bash
# Runs every benchmark (the bench preset, Release) and prints one table: each
# figure, its naive baseline and physical floor from the same run, the
# ratios, and whether the targets of the benchmarks issue are met.
#   bench/run.sh            # writes build/bench/results/*.json, prints the table
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh >/dev/null
cmake --preset bench >/dev/null
cmake --build --preset bench -j"$(nproc)" >/dev/null
out=build/bench/results
mkdir -p "$out"
b=build/bench/bench
# Ten runs of each; the table takes the minimum (bench/Stats.h says why).
# The runs of all benchmarks are interleaved in random order, so that a slow
# spell of the machine, which can last minutes, is shared out instead of
# falling on every run of one figure. (With five, three of four full runs on
# 2026-12-15 still had a figure whose every run fell in one.) About 18
# minutes in all, three of them the baseline's one frame of 10^5 joints.
reps=(--benchmark_repetitions=10 --benchmark_report_aggregates_only=true
      --benchmark_enable_random_interleaving=true)
"$b/bench_transforms" --benchmark_min_time=0.15 "${reps[@]}" --benchmark_format=json >"$out/transforms.json"
"$b/bench_load" "${reps[@]}" --benchmark_format=json >"$out/load.json"
"$b/bench_load" --memory >"$out/memory.json"
"$b/bench_render" --benchmark_format=json >"$out/render.json"
cli=build/bench/src/cli/skeleton-cli
big=$(mktemp --suffix=.skel)
trap 'rm -f "$big"' EXIT
"$b/bench_load" --write "$big"
/usr/bin/python3 - "$cli" "$big" >"$out/process.json" <<'PY'
import json, subprocess, sys, time
cli, big = sys.argv[1], sys.argv[2]
def best(args, runs=15):
    times = []
    for _ in range(runs):
        t = time.perf_counter()
        subprocess.run([cli] + args, check=True, stdout=subprocess.DEVNULL)
        times.append(time.perf_counter() - t)
    return min(times) * 1000
print(json.dumps({"render_ms": best(["render", "-o", "/tmp/skeleton-bench.png"]),
                  "empty_ms": best(["check"]),
                  "check_1m_ms": best(["check", big], runs=5)}))
PY
/usr/bin/python3 bench/table.py "$out"
