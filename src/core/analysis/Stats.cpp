#include "skeleton/analysis/Stats.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>

#include "skeleton/model/Bounds.h"
#include "skeleton/model/SkeletalModel.h"
#include "skeleton/posing/Mirror.h"

namespace skel {

namespace {

// The length of v's ground-plane part: its two coordinates other than `up`.
double horizontalLength(const glm::vec3& v, int up) {
    const int other = up == 1 ? 2 : 1;  // And x, which is never up.
    return std::hypot(static_cast<double>(v.x), static_cast<double>(v[other]));
}

std::string framesNeeded(int needed, int frames) {
    return "needs " + counted(static_cast<std::size_t>(needed), "frame") + ", the clip has " +
           std::to_string(frames);
}

// S: the largest side of the joints' box in frame 0.
double figureSize(const ClipPositions& p) {
    Bounds box;
    for (int j = 0; j < p.joints; ++j) {
        box.add(p.at(0, j));
    }
    const glm::vec3 s = box.size();
    return std::max({s.x, s.y, s.z});
}

// The lowest up coordinate of the feet (of every joint, without feet) in
// each frame, and its kGroundPercentile.
double estimateGround(const ClipPositions& p, const std::vector<int>& feet, int up) {
    std::vector<float> lowest(static_cast<std::size_t>(p.frames));
    for (int f = 0; f < p.frames; ++f) {
        float low = std::numeric_limits<float>::infinity();
        if (feet.empty()) {
            for (int j = 0; j < p.joints; ++j) {
                low = std::min(low, p.at(f, j)[up]);
            }
        }
        for (const int j : feet) {
            low = std::min(low, p.at(f, j)[up]);
        }
        lowest[static_cast<std::size_t>(f)] = low;
    }
    const auto rank = static_cast<std::ptrdiff_t>(kGroundPercentile * (p.frames - 1));
    std::nth_element(lowest.begin(), lowest.begin() + rank, lowest.end());
    return lowest[static_cast<std::size_t>(rank)];
}

// Contacts, their intervals and the skating of one foot.
FootStats footStats(const ClipPositions& p, int joint, const MotionStats& s) {
    FootStats out;
    out.joint = joint;
    std::vector<char> contact(static_cast<std::size_t>(p.frames));
    for (int f = 0; f < p.frames; ++f) {
        const bool in = p.at(f, joint)[s.up] - s.ground <= s.contactHeight;
        contact[static_cast<std::size_t>(f)] = in;
        if (!in) {
            continue;
        }
        ++out.contactFrames;
        if (f > 0 && contact[static_cast<std::size_t>(f) - 1]) {
            out.contacts.back().last = f;
        } else {
            out.contacts.push_back({f, f});
        }
    }
    if (p.frames < 2) {
        out.skating.absent = framesNeeded(2, p.frames);
        return out;
    }
    double sum = 0.0;
    int above = 0;
    for (int f = 0; f + 1 < p.frames; ++f) {
        if (contact[static_cast<std::size_t>(f)] && contact[static_cast<std::size_t>(f) + 1]) {
            const double speed =
                horizontalLength(p.at(f + 1, joint) - p.at(f, joint), s.up) / p.frameTime;
            sum += speed;
            above += speed > s.skateSpeed ? 1 : 0;
            ++out.skating.frames;
        }
    }
    if (out.skating.frames == 0) {
        out.skating.absent = "never in contact in two frames in a row";
        return out;
    }
    out.skating.meanSpeed = sum / out.skating.frames;
    out.skating.share = static_cast<double>(above) / out.skating.frames;
    return out;
}

void penetration(const ClipPositions& p, MotionStats& s) {
    float low = std::numeric_limits<float>::infinity();
    int frame = -1, joint = -1;
    for (int f = 0; f < p.frames; ++f) {
        for (int j = 0; j < p.joints; ++j) {
            if (p.at(f, j)[s.up] < low) {
                low = p.at(f, j)[s.up];
                frame = f;
                joint = j;
            }
        }
    }
    const double depth = s.ground - low;
    if (depth > 0.0) {
        s.penetration.depth = depth;
        s.penetration.frame = frame;
        s.penetration.joint = joint;
    }
}

// The mean length of the third finite difference over dt^3.
void jitter(const ClipPositions& p, MotionStats& s) {
    if (p.frames < 4) {
        s.jitter.absent = framesNeeded(4, p.frames);
        return;
    }
    double sum = 0.0;
    for (int f = 0; f + 3 < p.frames; ++f) {
        for (int j = 0; j < p.joints; ++j) {
            const glm::dvec3 d = glm::dvec3(p.at(f + 3, j)) - 3.0 * glm::dvec3(p.at(f + 2, j)) +
                                 3.0 * glm::dvec3(p.at(f + 1, j)) - glm::dvec3(p.at(f, j));
            sum += glm::length(d);
        }
    }
    const double dt = p.frameTime;
    s.jitter.meanJerk = sum / (static_cast<double>(p.frames - 3) * p.joints) / (dt * dt * dt);
}

// A bone's length in a frame is its child's translation from its parent
// (the rest offset with the child's position channels in place): the
// parent's world matrix is rigid, so this is the distance between the two
// joints, and exactly the rest length for a child without position channels.
void boneLengthDrift(const SkeletalModel& model, MotionStats& s) {
    const Clip& clip = model.clip();
    bool any = false;
    for (std::size_t j = 0; j < model.jointCount(); ++j) {
        const Joint& joint = model.joint(j);
        const double rest = glm::length(glm::dvec3(joint.offset));
        if (static_cast<int>(j) == model.rootIndex() || !(rest > 0.0)) {
            continue;  // No bone, or no length to drift from.
        }
        double drift = 0.0;
        if (joint.channels.hasPosition()) {
            double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
            for (int f = 0; f < clip.frameCount; ++f) {
                glm::vec3 t = joint.offset, degrees(0.0f);
                readChannelValues(joint.channels, clip.frame(f) + joint.firstChannel, t, degrees);
                const double length = glm::length(glm::dvec3(t));
                lo = std::min(lo, length);
                hi = std::max(hi, length);
            }
            drift = (hi - lo) / rest;
        }
        if (!any || drift > s.boneLengthDrift.largest) {
            s.boneLengthDrift.largest = drift;
            s.boneLengthDrift.joint = static_cast<int>(j);
        }
        any = true;
    }
    if (!any) {
        s.boneLengthDrift.absent = "no bone of nonzero rest length";
    }
}

void rootPath(const SkeletalModel& model, const ClipPositions& p, MotionStats& s) {
    if (p.frames < 2) {
        s.path.absent = framesNeeded(2, p.frames);
        return;
    }
    const int root = model.rootIndex();
    double length = 0.0;
    for (int f = 0; f + 1 < p.frames; ++f) {
        length += horizontalLength(p.at(f + 1, root) - p.at(f, root), s.up);
    }
    s.path.length = length;
    s.path.meanSpeed = length / ((p.frames - 1) * p.frameTime);
}

bool finiteOrUnset(const std::optional<double>& v) {
    return !v || std::isfinite(*v);
}

// The options' first fault, or "".
std::string badOptions(const SkeletalModel& model, const StatsOptions& o) {
    if (o.up != 1 && o.up != 2) {
        return "the up axis must be 1 (y) or 2 (z), not " + std::to_string(o.up);
    }
    if (!finiteOrUnset(o.ground) || !finiteOrUnset(o.contactHeight) ||
        !finiteOrUnset(o.skateSpeed)) {
        return "the ground, contact height and skate speed must be finite";
    }
    if ((o.contactHeight && *o.contactHeight < 0.0) || (o.skateSpeed && *o.skateSpeed < 0.0)) {
        return "the contact height and skate speed must be 0 or more";
    }
    for (const int j : o.feet) {
        if (j < 0 || static_cast<std::size_t>(j) >= model.jointCount()) {
            return "foot joint " + std::to_string(j) + " is not a joint of the model (0.." +
                   std::to_string(static_cast<long long>(model.jointCount()) - 1) + ")";
        }
    }
    return "";
}

}  // namespace

Feet findFeet(const SkeletalModel& model, int up) {
    Feet out;
    const Symmetry symmetry = findSymmetry(model);
    if (!symmetry.found) {
        out.absent = "no mirror symmetry found";
        return out;
    }
    const std::vector<glm::vec3> rest = restPositions(model);
    const glm::vec3 size = restBounds(model).size();
    const float tolerance = kMirrorTolerance * std::max({size.x, size.y, size.z});
    int lowest[2] = {-1, -1};  // Left, right.
    for (std::size_t j = 0; j < model.jointCount(); ++j) {
        const float across = glm::dot(rest[j] - symmetry.origin, symmetry.normal);
        if (!model.joint(j).children.empty() || std::abs(across) <= tolerance) {
            continue;
        }
        int& best = lowest[across > 0.0f ? 0 : 1];
        if (best < 0 || rest[j][up] < rest[static_cast<std::size_t>(best)][up]) {
            best = static_cast<int>(j);
        }
    }
    for (int side = 0; side < 2; ++side) {
        if (lowest[side] >= 0) {
            out.joints.push_back(lowest[side]);
            out.sides.push_back(side == 0 ? 1 : -1);
        }
    }
    if (out.joints.empty()) {
        out.absent = "no leaf joint off the mirror plane";
    }
    return out;
}

MotionStats computeStats(const SkeletalModel& model, const ClipPositions& p,
                         const StatsOptions& options) {
    MotionStats s;
    s.frames = p.frames;
    s.joints = p.joints;
    s.frameTime = p.frameTime;
    s.up = options.up;
    s.size = p.frames > 0 ? figureSize(p) : 0.0;
    Feet feet;
    if (options.feet.empty()) {
        feet = findFeet(model, options.up);
        s.feetAbsent = feet.absent;
    } else {
        feet.joints = options.feet;
        feet.sides.assign(options.feet.size(), 0);
    }
    s.groundGiven = options.ground.has_value();
    s.ground = s.groundGiven ? *options.ground : estimateGround(p, feet.joints, options.up);
    s.contactHeightGiven = options.contactHeight.has_value();
    s.contactHeight = options.contactHeight.value_or(kContactHeightOfSize * s.size);
    s.skateSpeedGiven = options.skateSpeed.has_value();
    s.skateSpeed = options.skateSpeed.value_or(kSkateSpeedOfSize * s.size);
    for (std::size_t i = 0; i < feet.joints.size(); ++i) {
        s.feet.push_back(footStats(p, feet.joints[i], s));
        s.feet.back().side = feet.sides[i];
    }
    penetration(p, s);
    jitter(p, s);
    boneLengthDrift(model, s);
    rootPath(model, p, s);
    return s;
}

bool computeStats(SkeletalModel& model, const StatsOptions& options, MotionStats& out,
                  Diagnostic* diag) {
    if (model.clip().empty()) {
        return fail(diag, model.sourceName(), 0,
                    "no motion to measure: the statistics need a clip with frames");
    }
    if (const std::string why = badOptions(model, options); !why.empty()) {
        return fail(diag, model.sourceName(), 0, why);
    }
    const ClipPositions positions = samplePositions(model);
    out = computeStats(model, positions, options);
    return true;
}

}  // namespace skel
