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
"$b/bench_transforms" --benchmark_min_time=0.3 --benchmark_format=json >"$out/transforms.json"
"$b/bench_load" --benchmark_format=json >"$out/load.json"
"$b/bench_load" --memory >"$out/memory.json"
"$b/bench_render" --benchmark_format=json >"$out/render.json"
cli=build/bench/src/cli/skeleton-cli
/usr/bin/python3 - "$cli" >"$out/process.json" <<'PY'
import json, subprocess, sys, time
cli = sys.argv[1]
def best(args, runs=15):
    times = []
    for _ in range(runs):
        t = time.perf_counter()
        subprocess.run([cli] + args, check=True, stdout=subprocess.DEVNULL)
        times.append(time.perf_counter() - t)
    return min(times) * 1000
print(json.dumps({"render_ms": best(["render", "-o", "/tmp/skeleton-bench.png"]),
                  "empty_ms": best(["check"])}))
PY
/usr/bin/python3 bench/table.py "$out"
