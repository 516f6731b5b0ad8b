// Stats: the numbers that tell how clean a motion is - the ground and the
// feet, foot contacts and skating, ground penetration, jitter, bone length
// drift and the root's path - each exactly as docs/stats.md defines it.
//
// computeStats samples every frame once (ClipPositions.h) and computes every
// number from those positions and the clip's channel values, in a few passes
// over them; it changes nothing in the model but its current frame. Lengths
// are in the figure's units, times in seconds. A number the clip is too
// short for, or that has nothing to measure, is absent: its `absent` says
// why in a few words, and its value is not to be read. Nothing is printed:
// the front end words the report.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "skeleton/analysis/ClipPositions.h"
#include "skeleton/formats/Diagnostic.h"

class SkeletalModel;

namespace skel {

// The defaults, relative to the figure's size S: the largest side of the box
// of its joints in the clip's first frame, as render::fitFor sizes a figure
// for the view. For a 1.7 m person S is about 1.7 m: Hc about 5 cm, Vs
// about 0.5 m/s.
inline constexpr double kContactHeightOfSize = 0.03;  // Hc = 0.03 S
inline constexpr double kSkateSpeedOfSize = 0.3;      // Vs = 0.3 S per second
// The estimated ground: this percentile (nearest rank, rounded down) of the
// lowest foot's up coordinate over the frames.
inline constexpr double kGroundPercentile = 0.05;

struct StatsOptions {
    int up = 1;                           // The up axis: 1 for y, 2 for z.
    std::optional<double> ground;         // g; estimated when not given.
    std::optional<double> contactHeight;  // Hc (>= 0); 0.03 S when not given.
    std::optional<double> skateSpeed;     // Vs (>= 0), units a second; 0.3 S when not given.
    std::vector<int> feet;                // Joint indices; empty: findFeet.
};

// The feet findFeet finds: the lowest leaf joint in the rest pose (along the
// up axis; of equals, the first in file order) on each side of the mirror
// plane of findSymmetry (Mirror.h), the left one first. A leaf within
// kMirrorTolerance of the rest box's largest side from the plane is on it,
// on neither side. Empty, with `absent` saying why, when the figure has no
// symmetry or no leaf off its plane; one foot when only one side has one.
struct Feet {
    std::vector<int> joints;
    std::vector<int> sides;  // +1 left (the side the plane's normal points to), -1 right.
    std::string absent;
};
Feet findFeet(const SkeletalModel& model, int up);

// Frames first..last (both included) in which a foot is in contact.
struct ContactInterval {
    int first = 0;
    int last = 0;
};

struct FootStats {
    int joint = -1;
    int side = 0;  // +1 left, -1 right as findFeet found it; 0 for a foot named in the options.
    int contactFrames = 0;
    std::vector<ContactInterval> contacts;
    // Foot skating: the mean horizontal speed over the frames f in contact at
    // f and f + 1 (`frames` of them), and the share of those above Vs.
    struct {
        int frames = 0;
        double meanSpeed = 0.0;
        double share = 0.0;
        std::string absent;
    } skating;
};

struct MotionStats {
    int frames = 0;
    int joints = 0;
    double frameTime = 0.0;
    int up = 1;
    double size = 0.0;  // S
    double ground = 0.0;
    bool groundGiven = false;
    double contactHeight = 0.0;
    bool contactHeightGiven = false;
    double skateSpeed = 0.0;
    bool skateSpeedGiven = false;
    std::vector<FootStats> feet;
    std::string feetAbsent;  // Why there are no feet (findFeet), when none.
    // The deepest any joint goes under the ground; frame and joint -1 when
    // none goes under it (depth 0).
    struct {
        double depth = 0.0;
        int frame = -1;
        int joint = -1;
    } penetration;
    // The mean jerk, units a second cubed.
    struct {
        double meanJerk = 0.0;
        std::string absent;
    } jitter;
    // The largest drift of a bone's length over its rest length, and the
    // child joint of that bone (of equals, the first in file order).
    struct {
        double largest = 0.0;
        int joint = -1;
        std::string absent;
    } boneLengthDrift;
    // The root's path along the ground plane and its mean speed.
    struct {
        double length = 0.0;
        double meanSpeed = 0.0;
        std::string absent;
    } path;
};

// Every number for the model's clip. False, with *diag filled and `out`
// untouched, when the model has no clip, or the options are bad (an up axis
// other than 1 or 2, a foot outside the joints, a value not finite, a
// negative Hc or Vs). The model is left on the clip's last frame.
bool computeStats(SkeletalModel& model, const StatsOptions& options, MotionStats& out,
                  Diagnostic* diag = nullptr);

// The same from positions already sampled from this model's clip, with
// options already checked.
MotionStats computeStats(const SkeletalModel& model, const ClipPositions& positions,
                         const StatsOptions& options);

}  // namespace skel
