"""Prints the benchmark table from bench/run.sh's JSON results (argv[1]):
figure, project, peer (assimp, three.js, a process per frame) or textbook
baseline, floor, ratio, target, and whether it is met. Figures of the three
BVH files are given in one cell, "CMU / Bandai / 20,000-frame clip"."""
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
                        if not p.startswith(("min_time:", "iterations:", "real_time", "process_time")))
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
    rows.append((what, f"{value:.{digits}f} {unit}", base, "", ratio, target, verdict))


def cells(values, digits, unit=""):
    """Several figures in one cell: "5.8 / 6.9 / 45 ms"."""
    return " / ".join(f"{v:.{digits}f}" for v in values) + unit


def digits_for(values):
    return 0 if min(values) >= 100 else 1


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
             f"{share_b:.0f}% ({b['fault_MB']:.0f} MB)", "", "", "", ""))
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
                 f"{rss / 1e6:.0f} MB ({rss / proc['joints']:.0f} B/joint)", "", "", "",
                 f"({proc[cmd]['seconds']:.1f} s)", ""))

# --- issue 31: BVH against real peers ----------------------------------------
bvh = by_name(load("bvh.json"))
# In run.sh's order, which three.json keeps.
three = {os.path.basename(k): v for k, v in load("three.json")["files"].items()}
files = list(three)
ms = {peer: [bvh[f"{peer}/{f}"]["real_time"] for f in files] for peer in ("Project", "Assimp", "Floor")}
parse = [min(three[f]["parse_ms"]) for f in files]
read_parse = [min(three[f]["read_and_parse_ms"]) for f in files]
project = ms["Project"]
pd = digits_for(project)


def versus(what, peer, target="", factor=None):
    ratios = [q / p for p, q in zip(project, peer)]
    verdict = "" if factor is None else ("met" if min(ratios) >= factor else "NOT met")
    rows.append((what, cells(project, pd, " ms"), cells(peer, digits_for(peer)), "",
                 cells(ratios, 1, "x"), target, verdict))


rows.append((f"BVH load: {' / '.join(files)} ({cells([bvh['Project/' + f]['MB'] for f in files], 1, ' MB')})",
             "", "", "", "", "", ""))
versus("  project loadSkeleton vs assimp ReadFile", ms["Assimp"], ">= 8x assimp", 8)
versus("  vs three.js BVHLoader.parse, text in memory", parse, ">= 20x three.js", 20)
versus("  vs three.js, file read + parse", read_parse)
over = [p / f for p, f in zip(project, ms["Floor"])]
rows.append(("  vs the floor: read + from_chars every number", cells(project, pd, " ms"), "",
             cells(ms["Floor"], 1), cells(over, 2, "x floor"), "<= 1.5x floor",
             "met" if max(over) <= 1.5 else "NOT met"))

cm = load("clip_memory.json")
budget = cm["values_bytes"] + cm["skeleton_bytes"]
peak, kept = cm["peak_rss_added_bytes"] / budget, cm["resident_added_bytes"] / budget
rows.append((f"clip memory, {cm['frames']} frames x {cm['joints']} joints: peak RSS of the load "
             "/ (values as floats + skeleton)",
             f"{cm['peak_rss_added_bytes'] / 1e6:.1f} MB", "", f"{budget / 1e6:.2f} MB",
             f"{peak:.2f}x", "<= 1.25x", "met" if peak <= 1.25 else "NOT met"))
rows.append(("  resident after the load (the text freed)", f"{cm['resident_added_bytes'] / 1e6:.1f} MB",
             "", f"{budget / 1e6:.2f} MB", f"{kept:.2f}x", "", ""))

seq = load("sequence.json")
rows.append(("render --frames 0:299 of the CMU clip, 800x600, vs a process per frame",
             f"{seq['sequence_fps']:.0f} frames/s ({seq['sequence_cores']:.1f} cores)",
             f"{seq['per_process_fps']:.1f}", "",
             f"{seq['sequence_fps'] / seq['per_process_fps']:.0f}x", ">= 4x",
             "met" if seq["sequence_fps"] >= 4 * seq["per_process_fps"] else "NOT met"))
p38, b38 = r["Project/38"], r["Baseline/38"]
rows.append(("playback frame, CMU figure (38 joints), 800x600 llvmpipe, vs textbook",
             f"{p38['real_time']:.2f} ms", f"{b38['real_time']:.1f}", "",
             f"{b38['real_time'] / p38['real_time']:.1f}x", ">= 3x, golden match",
             "met" if b38["real_time"] >= 3 * p38["real_time"] and p38.get("matches_reference") == 1
             else "NOT met"))

viewer = load("viewer.json")
rows.append(("  the viewer's own frame, panel shown, playing it (median), vs that headless frame",
             f"{viewer['median_ms']:.2f} ms", f"{p38['real_time']:.2f}", "",
             f"{viewer['median_ms'] / p38['real_time']:.2f}", "<= 2",
             "met" if viewer["median_ms"] <= 2 * p38["real_time"] else "NOT met"))

video = load("video.json")
pipeline = video["png_render_seconds"] + video["ffmpeg_seconds"]
rows.append((f"render -o OUT.mp4, CMU frames 0:2751:4 ({video['frames']}), 800x600, vs "
             "render --frames to PNGs + ffmpeg -c:v libx264",
             f"{video['mp4_fps']:.0f} frames/s", f"{video['pipeline_fps']:.0f}", "",
             f"{pipeline / video['mp4_seconds']:.1f}x", ">= 2x",
             "met" if pipeline >= 2 * video["mp4_seconds"] else "NOT met"))
blender = load("blender.json")
blender_fps = blender["frames"] / (blender["import_seconds"] + blender["render_seconds"])
rows.append((f"  vs Blender 3.4.1: import + Workbench render of {blender['frames']} frames to H.264",
             f"{video['mp4_fps']:.0f} frames/s", f"{blender_fps:.1f}", "",
             f"{video['mp4_fps'] / blender_fps:.0f}x", ">= 30x",
             "met" if video["mp4_fps"] >= 30 * blender_fps else "NOT met"))
rows.append((f"render --each over {video['each_copies']} copies (400x300) vs one after another",
             f"{video['each_seconds']:.1f} s", f"{video['serial_seconds']:.1f}", "",
             f"{video['serial_seconds'] / video['each_seconds']:.2f}x", ">= 1.7x",
             "met" if video["serial_seconds"] >= 1.7 * video["each_seconds"] else "NOT met"))
rows.append((f"peak RSS of a 20,000-frame clip's video ({video['long_clip_video_frames']} frames "
             "at 30 fps, 800x600)", f"{video['long_clip_peak_rss_bytes'] / 1e6:.0f} MB", "", "",
             "", "", ""))

# --- this round: many characters, strobes, stats, glTF ------------------------
viewer16 = load("viewer16.json")
rows.append(("the viewer's frame, 16 CMU characters playing (median), vs one character's",
             f"{viewer16['median_ms']:.2f} ms", f"{viewer['median_ms']:.2f}", "",
             f"{viewer16['median_ms'] / viewer['median_ms']:.2f}", "<= 2",
             "met" if viewer16["median_ms"] <= 2 * viewer["median_ms"] else "NOT met"))
s1, s100 = r["Strobe/1"]["real_time"], r["Strobe/100"]["real_time"]
rows.append(("render --strobe of 100 CMU frames vs one frame (bound: bench/NOTES.md)",
             f"{s100:.1f} ms", f"{s1:.1f}", "", f"{s100 / s1:.1f}", "<= 3",
             "met" if s100 <= 3 * s1 else "NOT met"))
st = by_name(load("stats.json"))["StatsRatio"]
rows.append(("stats of a 20,000-frame clip vs sampling every frame of it",
             f"{st['stats_ms']:.0f} ms", f"{st['sampling_ms']:.0f}", "", f"{st['ratio']:.2f}",
             "<= 2", "met" if st["ratio"] <= 2 else "NOT met"))
gl = by_name(load("gltf.json"))
three_gltf = load("three_gltf.json")
gp, ga = gl["Project/gltf"]["real_time"], gl["Assimp/gltf"]["real_time"]
warm = min(three_gltf["parse_ms"][1:])
rows.append(("glTF load, 1,000 joints x 1,000 keys (bound: bench/NOTES.md): vs assimp ReadFile",
             f"{gp:.0f} ms", f"{ga:.1f}", "", f"{ga / gp:.2f}x", "", ""))
rows.append(("  vs three.js GLTFLoader.parse, warm", f"{gp:.0f} ms", f"{warm:.1f}", "",
             f"{warm / gp:.2f}x", "", ""))
gw = by_name(load("gltf_write.json"))["WriteGlb"]["real_time"]
rows.append(("convert the CMU clip to .glb (no process start)", f"{gw:.1f} ms", "", "", "",
             "< 50 ms", "met" if gw < 50 else "NOT met"))

header = ("figure", "project", "peer / baseline", "floor", "ratio", "target", "")
widths = [max(len(str(x[i])) for x in rows + [header]) for i in range(len(header))]
for line in [header] + rows:
    print(" | ".join(str(c).ljust(w) for c, w in zip(line, widths)).rstrip())
