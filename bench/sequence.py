"""Frame sequences, timed by bench/run.sh: `skeleton-cli render FILE --frames
0:299 -o DIR/` against one `skeleton-cli render FILE --frame N -o DIR/N.png`
process per frame, as a shell loop would do it, in the same run. The
per-process baseline runs 30 of the 300 frames (every tenth) and is scaled.
Each is run `runs` times, alternated; the figure is the fastest (bench/Stats.h
says why). Prints JSON: frames per second of each, and the cores the sequence
kept busy (its CPU time over its wall time).
    python3 sequence.py SKELETON_CLI FILE.bvh OUT_DIR [RUNS]"""
import json
import os
import shutil
import subprocess
import sys
import time

cli, bvh, out = sys.argv[1:4]
runs = int(sys.argv[4]) if len(sys.argv) > 4 else 3
FRAMES, SAMPLE = 300, range(0, 300, 10)


def timed(args):
    """Wall and CPU seconds (user + system, its threads included) of one run."""
    start = time.perf_counter()
    p = subprocess.Popen([cli] + args, stdout=subprocess.DEVNULL)
    _, status, usage = os.wait4(p.pid, 0)
    if status != 0:
        sys.exit(f"skeleton-cli {' '.join(args)} failed")
    return time.perf_counter() - start, usage.ru_utime + usage.ru_stime


sequence, single = [], []
for _ in range(runs):
    shutil.rmtree(out, ignore_errors=True)
    sequence.append(timed(["render", bvh, "--frames", f"0:{FRAMES - 1}", "-o", out + "/"]))
    pngs = sorted(os.listdir(out))
    if len(pngs) != FRAMES:
        sys.exit(f"render --frames wrote {len(pngs)} files, not {FRAMES}")
    png_bytes = sum(os.path.getsize(os.path.join(out, p)) for p in pngs) / FRAMES
    shutil.rmtree(out)
    os.makedirs(out)
    total = 0.0
    for n in SAMPLE:
        total += timed(["render", bvh, "--frame", str(n), "-o", f"{out}/{n}.png"])[0]
    single.append(total)
shutil.rmtree(out, ignore_errors=True)
wall, cpu = min(sequence)
print(json.dumps({
    "frames": FRAMES,
    "sequence_fps": FRAMES / wall,
    "sequence_seconds": wall,
    "sequence_cores": cpu / wall,
    "png_bytes": png_bytes,
    "per_process_fps": len(SAMPLE) / min(single),
    "per_process_seconds_each": min(single) / len(SAMPLE),
    "load_average": os.getloadavg()[0],
}))
