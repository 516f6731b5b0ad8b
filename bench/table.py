"""Prints the benchmark table from bench/run.sh's JSON results (argv[1])."""
import json
import os
import sys

out = sys.argv[1]


def load(name):
    with open(os.path.join(out, name)) as f:
        return json.load(f)


def by_name(data):
    """Each benchmark's figures: the minimum over repetitions where the run
    has them (see bench/Stats.h), else the single run."""
    runs = {}
    for b in data["benchmarks"]:
        if b.get("aggregate_name") == "min":
            runs[b["run_name"]] = b
        elif b.get("run_type", "iteration") == "iteration":
            runs.setdefault(b["name"], b)
    return runs


rows = []


def row(what, value, unit, baseline=None, floor=None, target="", met=None):
    ratio_b = f"{baseline / value:.1f}x faster" if baseline else ""
    ratio_f = f"{value / floor:.1f}x floor" if floor else ""
    verdict = "" if met is None else ("met" if met else "NOT met")
    rows.append((what, f"{value:.2f} {unit}", f"{baseline:.2f}" if baseline else "",
                 f"{floor:.2f}" if floor else "", ratio_b, ratio_f, target, verdict))


t = by_name(load("transforms.json"))
def tr(kind, shape, n):
    return t[f"{kind}/shape:{shape}/joints:{n}/real_time"]["ns/joint"]

for label, shape, n in [("human 10^3", 0, 1000), ("human 10^5", 0, 100000),
                        ("human 10^6", 0, 1000000), ("star 10^5", 1, 100000),
                        ("chain 10^4", 2, 10000)]:
    pj, bj, fj = tr("ProjectJoints", shape, n), tr("BaselineJoints", shape, n), tr("FloorJoints", shape, n)
    pb, bb, fb = (tr("ProjectJointsAndBones", shape, n), tr("BaselineJointsAndBones", shape, n),
                  tr("FloorJointsAndBones", shape, n))
    if label == "human 10^5":
        row(f"transforms, joints, {label}", pj, "ns/joint", bj, fj, "<= 1.5x floor", pj <= 1.5 * fj)
        row(f"transforms, joints+bones, {label}", pb, "ns/joint", bb, fb,
            "<= 3x floor, >= 8x baseline", pb <= 3 * fb and bb >= 8 * pb)
        rows[-1] = rows[-1][:7] + ((("met" if pb <= 3 * fb else "NOT met") + " (floor), " +
                                    ("met" if bb >= 8 * pb else "NOT met") + " (baseline)"),)
        # How near the floor a design without the recursion gets (bench (d)).
        row(f"  reference: flat parents-first loop, joints, {label}", tr("FlatJoints", shape, n),
            "ns/joint", bj, fj)
        row(f"  reference: flat loop, joints+bones, bone matrices made in advance, {label}",
            tr("FlatJointsAndBones", shape, n), "ns/joint", bb, fb)
        # The least a recursion over the Joint* tree does (bench (e)).
        row(f"  reference: a bare visit of the Joint* tree, each transform copied, {label}",
            tr("VisitJoints", shape, n), "ns/joint", bj, fj)
        # The walk's own bytes, streamed (bench (g)).
        row(f"  reference: the walk's own bytes streamed, joints+bones, {label}",
            tr("TrafficJointsAndBones", shape, n), "ns/joint", bb, fb)
    else:
        row(f"transforms, joints, {label}", pj, "ns/joint", bj, fj)
        row(f"transforms, joints+bones, {label}", pb, "ns/joint", bb, fb)
        if label == "human 10^6":
            row(f"  reference: the walk's own bytes streamed, joints+bones, {label}",
                tr("TrafficJointsAndBones", shape, n), "ns/joint", bb, fb)
        if label in ("star 10^5", "chain 10^4"):
            row(f"  reference: a bare visit of the Joint* tree, each transform copied, {label}",
                tr("VisitJoints", shape, n), "ns/joint", bj, fj)
        if label == "chain 10^4":
            # The least a chain's products take, one after another (bench (f)).
            row(f"  reference: the chain's products alone, each from the last in registers, {label}",
                tr("ProductChain", shape, n), "ns/joint", bj, fj)
chain, tree = tr("ProjectJoints", 2, 10000), tr("ProjectJoints", 0, 100000)
row("transforms, chain / tree per joint", chain / tree, "ratio", target="<= 1.5", met=chain / tree <= 1.5)
# What the same ratio would be if the walk did nothing on the chain but its
# products (bench (f)), and as much as now on the tree.
row("  reference: the chain's products alone / tree per joint", tr("ProductChain", 2, 10000) / tree,
    "ratio")
big = tr("ProjectJointsAndBones", 0, 1000000) * 1e6
mid = tr("ProjectJointsAndBones", 0, 100000) * 1e5
row("transforms, 10^6 / 10^5 total time", big / mid, "ratio", target="<= 11", met=big / mid <= 11)
# The floor's own ratio: how much of it the cache makes, for a loop that
# does nothing but stream the bytes (10^5 joints fit in the cache, 10^6 not).
row("  reference: 10^6 / 10^5 total time, the floor (joints + bones)",
    tr("FloorJointsAndBones", 0, 1000000) * 10 / tr("FloorJointsAndBones", 0, 100000), "ratio")
# Where the walk at 10^6 stands against a stream of its own bytes (bench
# (g)), and where the ratio's target would need it: below 1, faster than
# that loop, which does nothing but move those bytes.
streamed = tr("TrafficJointsAndBones", 0, 1000000)
row("  reference: joints+bones at 10^6 / the walk's own bytes streamed at 10^6",
    tr("ProjectJointsAndBones", 0, 1000000) / streamed, "ratio")
row("  reference: the 10^6 figure the target needs (11/10 of 10^5) / the same stream",
    1.1 * tr("ProjectJointsAndBones", 0, 100000) / streamed, "ratio")

l = by_name(load("load.json"))
for n in (1000, 100000, 1000000):
    p, b, f = (l[f"{k}/{n}/real_time"] for k in ("Project", "Baseline", "Floor"))
    def mbs_of(r):
        return r["MB"] / (r["real_time"] / 1000.0)  # real_time in ms
    def ns_of(r):
        return r["real_time"] * 1e6 / n  # ns a joint
    mbs = mbs_of(p)
    if n == 1000000:
        row(f"load 10^6 joints (ms)", p["real_time"], "ms", b["real_time"], f["real_time"],
            ">= 4x baseline, <= 2x floor",
            b["real_time"] >= 4 * p["real_time"] and p["real_time"] <= 2 * f["real_time"])
    else:
        row(f"load 10^{len(str(n)) - 1} joints (ms)", p["real_time"], "ms", b["real_time"], f["real_time"])
    rows.append((f"  load 10^{len(str(n)) - 1}: MB/s project / baseline / floor",
                 f"{mbs:.0f}", f"{mbs_of(b):.0f}", f"{mbs_of(f):.0f}", "", "", "", ""))
    rows.append((f"  load 10^{len(str(n)) - 1}: ns/joint project / baseline / floor",
                 f"{ns_of(p):.1f}", f"{ns_of(b):.1f}", f"{ns_of(f):.1f}", "", "", "", ""))
    if n == 1000000:
        # What a load did until 2026-12-16: the load and the first
        # computeTransforms, the time to a model that can be drawn.
        row("  load + computeTransforms, 10^6 (the time to a model that can be drawn)",
            l[f"ProjectThenCompute/{n}/real_time"]["real_time"], "ms", b["real_time"], f["real_time"])
        # The floor plus building the assignment's tree, nothing else (bench (d)).
        row("  reference: from_chars + new Joint + children.push_back only, 10^6",
            l[f"TreeOnly/{n}/real_time"]["real_time"], "ms", b["real_time"], f["real_time"])

r = by_name(load("render.json"))
p13 = r["Project/13/min_time:1.000/real_time"]
b13 = r["Baseline/13/iterations:3/real_time"]
row("render 13 joints (ms/frame)", p13["real_time"], "ms", b13["real_time"], None,
    ">= 3x baseline, golden match", b13["real_time"] >= 3 * p13["real_time"] and p13["matches_reference"] == 1)
p4 = r["Project/10011/min_time:1.000/real_time"]
b4 = r["Baseline/10011/iterations:3/real_time"]
row("render 10^4 joints (ms/frame)", p4["real_time"], "ms", b4["real_time"], None, ">= 20x baseline",
    b4["real_time"] >= 20 * p4["real_time"])
p5 = r["Project/100010/min_time:1.000/real_time"]
b5 = r["Baseline/100010/iterations:1/real_time"]
row("render 10^5 joints (ms/frame)", p5["real_time"], "ms", b5["real_time"], None, "< 2000 ms",
    p5["real_time"] < 2000)

proc = load("process.json")
# The whole-process time before the benchmarks issue's work: 257 ms, measured
# on this machine kind at 4c8c6c7 (2026-12-15) with the same script.
BEFORE_RENDER_MS = 257.0
row("skeleton-cli render, 13 joints, whole process", proc["render_ms"], "ms",
    target=f"<= 60% of {BEFORE_RENDER_MS:.0f} ms", met=proc["render_ms"] <= 0.6 * BEFORE_RENDER_MS)
row("skeleton-cli check (an empty run of the same binary)", proc["empty_ms"], "ms")
row("skeleton-cli check, 10^6-joint file, whole process", proc["check_1m_ms"], "ms",
    target="<= 500 ms (core: well under 1 s)", met=proc["check_1m_ms"] <= 500)
mem = load("memory.json")["peak_rss_bytes_per_joint"]
row("memory, loaded + computed 10^6 joints", mem, "B/joint", target="<= 300", met=mem <= 300)

header = ("figure", "project", "baseline", "floor", "vs baseline", "vs floor", "target", "")
widths = [max(len(str(x[i])) for x in rows + [header]) for i in range(len(header))]
for line in [header] + rows:
    print(" | ".join(str(c).ljust(w) for c, w in zip(line, widths)).rstrip())
