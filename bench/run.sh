#!/usr/bin/env bash
# Runs every benchmark (the bench preset, Release) and prints one table: each
# figure, the peer's or textbook baseline's and the floor's from the same
# run, the ratio, and whether the issues' targets are met. Installs
# what it needs first: Debian packages (assimp among them) by
# scripts/deps.sh, three.js from npm into a cache folder by scripts/three.sh.
# A few minutes in all.
#   bench/run.sh            # writes build/bench/results/*.json, prints the table
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh >/dev/null
three_dir=$(bash scripts/three.sh)
cmake --preset bench >/dev/null
cmake --build --preset bench -j"$(nproc)" >/dev/null
# The viewer too, for its own frame (viewer_frame.sh); CI builds only the above.
cmake --build --preset bench -j"$(nproc)" --target skeleton >/dev/null
out=build/bench/results
mkdir -p "$out"
b=build/bench/bench
# Several runs of each; the table takes the minimum (bench/Stats.h says why).
# The runs of all benchmarks of a program are interleaved in random order, so
# that a slow spell of the machine is shared out instead of falling on every
# run of one figure.
reps=(--benchmark_report_aggregates_only=true --benchmark_enable_random_interleaving=true)
"$b/bench_transforms" --benchmark_min_time=0.1 --benchmark_repetitions=8 "${reps[@]}" \
    --benchmark_format=json >"$out/transforms.json"
"$b/bench_load" --benchmark_repetitions=8 "${reps[@]}" --benchmark_format=json >"$out/load.json"
"$b/bench_render" --benchmark_format=json >"$out/render.json"
cli=build/bench/src/cli/skeleton-cli
big=$(mktemp --suffix=.skel)
png=$(mktemp --suffix=.png)
tmp=$(mktemp -d)
trap 'rm -rf "$big" "$png" "$tmp"' EXIT

# BVH load: the CMU file, the large Bandai-Namco file when ../shared/bvh has
# it (its CC BY-NC licence keeps it out of the repository) and a 20,000-frame
# clip of the CMU rig (15 MB), by the project, assimp and the floor
# (bench_bvh), and three.js (node).
cmu=tests/data/bvh/cmu_01_01_zyx.bvh
bandai=../shared/bvh/bandai_dance_6ch_large.bvh
clip=$tmp/cmu_20000_frames.bvh
"$b/bench_bvh" --write-clip "$cmu" "$clip"
bvh=("$cmu")
if [ -f "$bandai" ]; then
    bvh+=("$bandai")
else
    echo "bench: $bandai is not there; its row is left out" >&2
fi
bvh+=("$clip")
"$b/bench_bvh" --benchmark_repetitions=8 "${reps[@]}" --benchmark_format=json "${bvh[@]}" \
    >"$out/bvh.json"
node bench/three_bvh.mjs "$three_dir" 5 "${bvh[@]}" >"$out/three.json"
# The clip's memory, in a fresh process.
"$b/bench_bvh" --memory "$clip" >"$out/clip_memory.json"
# Frame sequences against a process per frame.
/usr/bin/python3 bench/sequence.py "$cli" "$cmu" "$tmp/frames" >"$out/sequence.json"
# Videos against PNGs + ffmpeg, --each against one after another, and the
# peak memory of the 20,000-frame clip's video. ffmpeg (the peer's encoder)
# is for this script only, so it is installed here rather than by deps.sh.
sudo_=()
if [ "$(id -u)" -ne 0 ]; then sudo_=(sudo); fi
if ! command -v ffmpeg >/dev/null; then
    echo "bench: installing ffmpeg with apt-get for the PNG + ffmpeg peer" >&2
    DEBIAN_FRONTEND=noninteractive "${sudo_[@]}" apt-get install -y -qq --no-install-recommends ffmpeg >/dev/null
fi
mkdir -p "$tmp/video"
/usr/bin/python3 bench/video.py "$cli" "$cmu" "$clip" "$tmp/video" >"$out/video.json"
# Blender 3.4.1 (Debian's) rendering the same frames, for this script only.
if ! command -v blender >/dev/null; then
    echo "bench: installing blender with apt-get for the Blender peer" >&2
    DEBIAN_FRONTEND=noninteractive "${sudo_[@]}" apt-get install -y -qq --no-install-recommends blender >/dev/null
fi
blender -b --factory-startup --python-exit-code 1 -P bench/blender_peer.py -- \
    "$cmu" "$tmp/video/blender.mp4" 4 2>/dev/null | grep '^{' >"$out/blender.json"
# The window's own frame, playing the CMU clip with the panel shown.
bash bench/viewer_frame.sh build/bench/src/app/skeleton "$cmu" >"$out/viewer.json"

# Sixteen characters playing in the window against one (issue 37).
bash bench/viewer_frame.sh build/bench/src/app/skeleton $(printf "$cmu %.0s" $(seq 16)) \
    >"$out/viewer16.json"
# Stats of the 20,000-frame clip against sampling it (issue 39).
"$b/bench_stats" --benchmark_filter=StatsRatio --benchmark_format=json >"$out/stats.json"
# glTF: load against assimp (bench_gltf writes the GLB) and three.js, and
# writing the CMU clip as GLB (issue 40).
glb=$tmp/bench-1000.glb
"$b/bench_gltf" --benchmark_repetitions=5 "${reps[@]}" --benchmark_format=json "$glb" \
    >"$out/gltf.json"
node bench/three_gltf.mjs "$three_dir" 6 "$glb" >"$out/three_gltf.json"
"$b/bench_gltf_write" --benchmark_repetitions=5 "${reps[@]}" --benchmark_format=json \
    >"$out/gltf_write.json"

"$b/bench_load" --write "$big"
# Peak resident memory, each in a fresh process.
{
    echo "{\"project\": $("$b/bench_load" --memory project "$big"),"
    echo " \"baseline\": $("$b/bench_load" --memory baseline "$big")}"
} >"$out/memory.json"
/usr/bin/python3 - "$cli" "$big" "$png" >"$out/process.json" <<'PY'
import json, os, subprocess, sys, time
cli, big, png = sys.argv[1:]
def peak(args):
    """Whole-process peak RSS (bytes) and wall time of one run."""
    start = time.perf_counter()
    p = subprocess.Popen([cli] + args, stdout=subprocess.DEVNULL)
    _, status, usage = os.wait4(p.pid, 0)
    if status != 0:
        sys.exit(f"skeleton-cli {' '.join(args)} failed")
    return {"peak_rss_bytes": usage.ru_maxrss * 1024, "seconds": time.perf_counter() - start}
print(json.dumps({"joints": 1 + 13 * ((10**6 - 1) // 13), "dump": peak(["dump", big]),
                  "render": peak(["render", big, "-o", png])}))
PY
/usr/bin/python3 bench/table.py "$out"
