#include "app/SaveName.h"

#include "skeleton/formats/DefaultSkeleton.h"
#include "skeleton/formats/Files.h"

namespace skel::app {

std::string defaultMotionPath(const std::string& source) {
    if (source == kDefaultSkeletonName) {
        return "human-edited.bvh";
    }
    if (source.empty() || source == kStdinName || source == "-") {
        return "motion-edited.bvh";
    }
    const std::size_t slash = source.find_last_of('/');
    const std::string folder = slash == std::string::npos ? "" : source.substr(0, slash + 1);
    std::string name = slash == std::string::npos ? source : source.substr(slash + 1);
    const std::size_t dot = name.find_last_of('.');
    if (dot != std::string::npos && dot > 0) {
        name.resize(dot);
    }
    for (char& c : name) {
        if (c == '<' || c == '>' || c == ' ' || c == '|' || c == '"' || c == '\'') {
            c = '_';
        }
    }
    if (name.empty() || name[0] == '-') {
        name.insert(0, "motion");
    }
    return folder + name + "-edited.bvh";
}

}  // namespace skel::app
