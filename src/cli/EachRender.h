// render --each A.bvh B.bvh ... -o OUTDIR [--video mp4|mkv|png]: one render
// a file, each exactly what `render FILE -o OUTDIR/STEM.EXT` with the same
// other options does (STEM: the file's name less its extension): a video
// OUTDIR/A.mp4 by default; with --video png, the picture OUTDIR/A.png, or
// with --frames, the folder OUTDIR/A/ of frame PNGs.
//
// The renders run as many at once as this process may use cores, each in a
// process of its own (fork, no exec): glad's GL entry points are globals of
// the process that every OSMesa context's set-up rewrites, so two contexts
// on two threads would race; and a process can fail, even crash, without
// stopping the others. Each file's lines (its render's own) are printed
// whole as it ends, its errors always naming the file. The exit status is 0
// when every file was written, 1 when any failed, 2 for bad usage (then no
// further file is started). SIGINT or SIGTERM stops every render (each
// removes its temporary file) and then ends this process by the signal.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace skel::cli {

struct Args;

// --each's files and --video as typed.
struct EachText {
    std::vector<std::string> files;
    std::string video;
};

// Declares --each and --video on `command`.
void declareEach(CLI::App& command, EachText& each);

// The output for `file` in `dir` by `video` ("mp4", "mkv" or "png") and
// whether --frames asks for a sequence: "DIR/STEM.EXT", or "DIR/STEM" for
// a sequence of PNGs.
std::string eachOutput(const std::string& dir, const std::string& file, const std::string& video,
                       bool sequence);

// Renders every --each file with `runOne` (render's own run, given `args`
// with FILE and --output set for that file, --each and --video cleared).
int runEach(const Args& args, int (*runOne)(const Args&));

// How many renders run at once: the cores this process may run on, at least 1.
unsigned eachJobs();

}  // namespace skel::cli
