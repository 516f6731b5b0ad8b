// SaveName: the file "Save motion as" suggests, so that saving never writes
// a surprising name into a surprising folder. Pure string work.
#pragma once

#include <string>

namespace skel::app {

// For a model loaded as `source` (SkeletalModel::sourceName): the file's
// stem (its name without folders and extension) and "-edited.bvh", in the
// folder of the opened file ("walks/run.bvh" -> "walks/run-edited.bvh"). The
// built-in figure and standard input have no file: "human-edited.bvh" and
// "motion-edited.bvh" in the current folder. A name never begins with '-' or
// holds a character a shell would have to quote ('<', '>', ' ' become '_').
std::string defaultMotionPath(const std::string& source);

}  // namespace skel::app
