"""Prints the benchmark table from bench/run.sh's JSON results (argv[1]):
figure, project, textbook baseline, ratio, target, and whether it is met."""
import json
import os
import sys

out = sys.argv[1]


def load(name):
    with open(os.path.join(out, name)) as f:
        return json.load(f)


def by_name(data):
    """Each benchmark's figures: the minimum over repetitions where the run
    has them (bench/Stats.h says why), else the single run; names without
    their /min_time:, /iterations: and /real_time suffixes."""
    runs = {}
    for b in data["benchmarks"]:
        name = "/".join(p for p in b.get("run_name", b["name"]).split("/")
                        if not p.startswith(("min_time:", "iterations:", "real_time")))
        if b.get("aggregate_name") == "min":
            runs[name] = b
        elif b.get("run_type", "iteration") == "iteration":
            runs.setdefault(name, b)
    return runs


rows = []


def row(what, value, unit, baseline=None, target="", met=None, digits=2, ratio=True):
    ratio = f"{baseline / value:.1f}x" if baseline and ratio else ""
    verdict = "" if met is None else ("met" if met else "NOT met")
    base = f"{baseline:.{digits}f}" if baseline else ""
    rows.append((what, f"{value:.{digits}f} {unit}", base, ratio, target, verdict))


t = by_name(load("transforms.json"))


def tr(kind, shape, n):
    return t[f"{kind}/shape:{shape}/joints:{n}"]["ns/joint"]


HUMAN, CHAIN, MOCAP = 0, 1, 2
pj, bj = tr("ProjectJoints", HUMAN, 100000), tr("BaselineJoints", HUMAN, 100000)
row("transforms, joints, crowd 10^5", pj, "ns/joint", bj,
    "<= 8 ns/joint (ozz LocalToModelJob ~8.2)", pj <= 8)
pb, bb = tr("ProjectJointsAndBones", HUMAN, 100000), tr("BaselineJointsAndBones", HUMAN, 100000)
row("transforms, joints + bones, crowd 10^5", pb, "ns/joint", bb, ">= 8x baseline", bb >= 8 * pb)
row("transforms, joints + bones, 38-joint mocap figure",
    tr("ProjectJointsAndBones", MOCAP, 38), "ns/joint", tr("BaselineJointsAndBones", MOCAP, 38))
chain = tr("ProjectJoints", CHAIN, 10000)
row("transforms, joints, chain 10^4 / crowd 10^5, per joint", chain / pj, "", None, "<= 2",
    chain / pj <= 2)
big = tr("ProjectJointsAndBones", HUMAN, 1000000) * 1e6
mid = pb * 1e5
row("transforms, joints + bones, 10^6 / 10^5, total time", big / mid, "", None,
    "about 10 (linear; 8-12)", 8 <= big / mid <= 12)
row("  copy-on-write stack: joints, chain 10^3 (baseline: by-value vector stack)",
    tr("ProjectJoints", CHAIN, 1000), "ns/joint", tr("VectorStackJoints", CHAIN, 1000))
row("  copy-on-write stack: joints, 38-joint mocap figure (baseline: by-value vector stack)",
    tr("ProjectJoints", MOCAP, 38), "ns/joint", tr("VectorStackJoints", MOCAP, 38))
pc, bc = t["ProjectClip"]["ns/joint-frame"], t["BaselineClip"]["ns/joint-frame"]
row("clip: setFrame, every frame of cmu_01_01_zyx.bvh (2752 x 38)" if t["ProjectClip"].get("real_file") else "clip: setFrame, every frame of a 2752 x 38 clip of its shape", pc, "ns/joint-frame", bc,
    ">= 3x baseline", bc >= 3 * pc)

ld = by_name(load("load.json"))
p, b = ld["Project/1000000"], ld["Baseline/1000000"]
row("load + compute, 10^6-joint .skel", p["real_time"], "ms", b["real_time"], ">= 2x baseline",
    b["real_time"] >= 2 * p["real_time"], digits=0)
p5, b5 = ld["Project/100000"], ld["Baseline/100000"]
row("  load + compute, 10^5 (memory reused by the allocator: no page faults)", p5["real_time"], "ms",
    b5["real_time"])
touch = ld["FirstTouch"]
ms_per_mb = touch["real_time"] / touch["MB"]
share_p = p["fault_MB"] * ms_per_mb / p["real_time"] * 100
share_b = b["fault_MB"] * ms_per_mb / b["real_time"] * 100
rows.append((f"  of which first touch of fresh memory ({ms_per_mb:.2f} ms/MB)",
             f"{share_p:.0f}% ({p['fault_MB']:.0f} MB)",
             f"{share_b:.0f}% ({b['fault_MB']:.0f} MB)", "", "", ""))
mem = load("memory.json")
mp, mb = mem["project"]["peak_rss_bytes_per_joint"], mem["baseline"]["peak_rss_bytes_per_joint"]
row("load + compute, 10^6: peak RSS added", mp, "B/joint", mb, "<= 450", mp <= 450, digits=0,
    ratio=False)

r = by_name(load("render.json"))
p13, b13 = r["Project/13"], r["Baseline/13"]
row("render a frame, 13 joints, 800x600 llvmpipe", p13["real_time"], "ms", b13["real_time"],
    "golden match", p13.get("matches_reference") == 1)
row("render a frame, 10^4 joints", r["Project/10011"]["real_time"], "ms",
    r["Baseline/10011"]["real_time"])

proc = load("process.json")
for cmd in ("dump", "render"):
    rss = proc[cmd]["peak_rss_bytes"]
    rows.append((f"skeleton-cli {cmd}, 10^6 joints: peak RSS of the process",
                 f"{rss / 1e6:.0f} MB ({rss / proc['joints']:.0f} B/joint)", "", "",
                 f"({proc[cmd]['seconds']:.1f} s)", ""))

header = ("figure", "project", "baseline", "ratio", "target", "")
widths = [max(len(str(x[i])) for x in rows + [header]) for i in range(len(header))]
for line in [header] + rows:
    print(" | ".join(str(c).ljust(w) for c, w in zip(line, widths)).rstrip())
