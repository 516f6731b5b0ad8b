"""Videos, timed by bench/run.sh (issue 38), each figure beside its peer from
the same run:
  - the CMU clip's frames 0:2751:4 (688 frames, 800x600) to H.264 by
    `render -o OUT.mp4`, against `render --frames` to PNGs followed by
    `ffmpeg -c:v libx264` (preset veryfast, CRF 20, yuv420p: the encoder
    settings render uses), the pipeline users run today;
  - `render --each` over 8 copies of the clip (the same frames, 400x300)
    against the 8 renders one after another;
  - the peak resident memory of `render -o OUT.mp4` of a 20,000-frame clip
    (bench_bvh --write-clip's, 5,000 frames at 30 fps), the whole process's
    as the kernel counts it (wait4's ru_maxrss, what /usr/bin/time -v prints).
Each timing is run `runs` times, alternated with its peer; the figure is the
fastest (bench/Stats.h says why). Prints JSON.
    python3 video.py SKELETON_CLI CMU.bvh CLIP_20000.bvh TMP_DIR [RUNS]"""
import json
import os
import shutil
import subprocess
import sys
import time

cli, cmu, clip, tmp = sys.argv[1:5]
runs = int(sys.argv[5]) if len(sys.argv) > 5 else 3
FRAMES = "0:2751:4"  # 688 frames, played at 30 fps.
COPIES = 8


def timed(argv):
    """Wall seconds and peak RSS (bytes) of one run; exits on a failure."""
    start = time.perf_counter()
    p = subprocess.Popen(argv, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    _, status, usage = os.wait4(p.pid, 0)
    if status != 0:
        sys.exit(f"{' '.join(argv)} failed")
    return time.perf_counter() - start, usage.ru_maxrss * 1024


def fresh(path):
    shutil.rmtree(path, ignore_errors=True)
    os.makedirs(path)
    return path


def mp4_direct():
    return timed([cli, "render", cmu, "--frames", FRAMES, "-o", os.path.join(tmp, "direct.mp4")])[0]


def png_then_ffmpeg():
    frames = fresh(os.path.join(tmp, "frames"))
    render = timed([cli, "render", cmu, "--frames", FRAMES, "-o", frames + "/"])[0]
    encode = timed(["ffmpeg", "-loglevel", "error", "-y", "-framerate", "30", "-pattern_type",
                    "glob", "-i", frames + "/*.png", "-c:v", "libx264", "-preset", "veryfast",
                    "-crf", "20", "-pix_fmt", "yuv420p", os.path.join(tmp, "ffmpeg.mp4")])[0]
    return render, encode


copies = []
for i in range(COPIES):
    copy = os.path.join(tmp, f"copy{i}.bvh")
    shutil.copyfile(cmu, copy)
    copies.append(copy)
small = ["--frames", FRAMES, "--size", "400x300"]


def each():
    out = fresh(os.path.join(tmp, "each"))
    return timed([cli, "render", "--each", *copies, *small, "-o", out])[0]


def one_after_another():
    out = fresh(os.path.join(tmp, "serial"))
    return sum(timed([cli, "render", c, *small, "-o", os.path.join(out, f"{i}.mp4")])[0]
               for i, c in enumerate(copies))


direct, pipeline, parallel, serial = [], [], [], []
for _ in range(runs):
    direct.append(mp4_direct())
    pipeline.append(png_then_ffmpeg())
    parallel.append(each())
    serial.append(one_after_another())
long_seconds, long_peak = timed([cli, "render", clip, "--fps", "30", "-o",
                                 os.path.join(tmp, "long.mp4")])
shutil.rmtree(os.path.join(tmp, "frames"), ignore_errors=True)
render_s, encode_s = min(pipeline, key=sum)
print(json.dumps({
    "frames": 688,
    "mp4_seconds": min(direct),
    "mp4_fps": 688 / min(direct),
    "png_render_seconds": render_s,
    "ffmpeg_seconds": encode_s,
    "pipeline_fps": 688 / (render_s + encode_s),
    "each_copies": COPIES,
    "each_seconds": min(parallel),
    "serial_seconds": min(serial),
    "long_clip_video_frames": 5000,
    "long_clip_seconds": long_seconds,
    "long_clip_peak_rss_bytes": long_peak,
    "load_average": os.getloadavg()[0],
}))
