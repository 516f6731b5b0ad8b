// The two six-channel BVH clips the tests use in place of Bandai-Namco's
// (CC BY-NC 4.0, so kept out of the repository; see tests/data/bvh/SOURCES.md),
// made here, at test time, the same on every run. They have the traits the
// originals were there for:
//   - 22 joints and 5 End Sites (at zero offset), and six channels on every
//     joint: XYZ position, then ZXY rotation;
//   - a root `joint_Root` at the origin, and `Hips` whose OFFSET
//     (0.85, 93.98, -452.2) is far from its position channels (near the
//     origin): positions replace OFFSET, they do not add to it;
//   - a rest pose lying along x (every bone's OFFSET is along x but the
//     hips', shoulders' and thighs' short side steps): rotations stand it up;
//   - 128 frames of a bow, and 1,901 frames of a dance, at 0.0333333 s.
// Every other joint's position channels hold its OFFSET.
#pragma once

#include <cmath>
#include <cstdio>
#include <iterator>
#include <string>

namespace skeltest {

inline const char kGeneratedBow[] = "generated_6ch_bow_zxy.bvh";
inline const char kGeneratedDance[] = "generated_6ch_dance_large.bvh";

namespace generated {

struct JointRow {
    const char* name;  // nullptr for an End Site.
    int depth;
    double offset[3];
};

// Pre-order, as the file lists them. The left side steps to -y (the world's
// +x once the hips stand up), the right to +y; right limbs run along -x.
inline const JointRow kJoints[] = {
    {"joint_Root", 0, {0, 0, 0}},   {"Hips", 1, {0.85, 93.98, -452.2}},
    {"Spine", 2, {15, 0, 0}},       {"Chest", 3, {10, 0, 0}},
    {"Neck", 4, {16, 0, 0}},        {"Head", 5, {7, 0, 0}},
    {nullptr, 6, {0, 0, 0}},        {"Shoulder_L", 4, {13, -5, 0}},
    {"UpperArm_L", 5, {5, 0, 0}},   {"LowerArm_L", 6, {25, 0, 0}},
    {"Hand_L", 7, {22, 0, 0}},      {nullptr, 8, {0, 0, 0}},
    {"Shoulder_R", 4, {13, 5, 0}},  {"UpperArm_R", 5, {-5, 0, 0}},
    {"LowerArm_R", 6, {-25, 0, 0}}, {"Hand_R", 7, {-22, 0, 0}},
    {nullptr, 8, {0, 0, 0}},        {"UpperLeg_L", 2, {-2, -7, 0}},
    {"LowerLeg_L", 3, {40, 0, 0}},  {"Foot_L", 4, {41, 0, 0}},
    {"Toes_L", 5, {12, 0, 0}},      {nullptr, 6, {0, 0, 0}},
    {"UpperLeg_R", 2, {-2, 7, 0}},  {"LowerLeg_R", 3, {-40, 0, 0}},
    {"Foot_R", 4, {-41, 0, 0}},     {"Toes_R", 5, {-12, 0, 0}},
    {nullptr, 6, {0, 0, 0}},
};

enum Index {
    kRoot = 0,
    kHips = 1,
    kSpine = 2,
    kChest = 3,
    kNeck = 4,
    kHead = 5,
    kShoulderL = 7,
    kUpperArmL = 8,
    kLowerArmL = 9,
    kHandL = 10,
    kShoulderR = 12,
    kUpperArmR = 13,
    kLowerArmR = 14,
    kHandR = 15,
    kUpperLegL = 17,
    kLowerLegL = 18,
    kFootL = 19,
    kToesL = 20,
    kUpperLegR = 22,
    kLowerLegR = 23,
    kFootR = 24,
    kToesR = 25,
};

struct Angles {
    double z = 0, x = 0, y = 0;  // Degrees, in the file's channel order.
};

constexpr double kPi = 3.14159265358979323846;

// Standing: the hips turn the spine up (+x to +y), the shoulders turn the
// arms out and the upper arms turn them down, the left thigh turns its +x
// chain down, the feet turn the toes forward (+z).
inline Angles standing(int joint) {
    switch (joint) {
        case kHips:
            return {90, 0, 0};
        case kShoulderL:
        case kShoulderR:
            return {-90, 0, 0};
        case kUpperArmL:
            return {-80, 0, 0};
        case kUpperArmR:
            return {80, 0, 0};
        case kLowerArmL:
            return {-10, 0, 0};
        case kLowerArmR:
            return {10, 0, 0};
        case kUpperLegL:
            return {180, 0, 0};
        case kLowerLegL:
            return {0, 0, 4};
        case kLowerLegR:
            return {0, 0, -4};
        case kFootL:
            return {0, 0, -90};
        case kFootR:
            return {0, 0, 90};
        default:
            return {};
    }
}

// A bow: the spine, chest, neck and head bend forward (75 degrees in all at
// the middle frame) and back, the upper arms turning so that the arms still
// hang; a slight sway keeps every frame distinct.
inline Angles bow(int joint, int frame, int frames) {
    const double s = std::sin(kPi * frame / (frames - 1));
    const double bend = 75.0 * s * s;
    Angles a = standing(joint);
    a.x += 0.5 * std::sin(0.1 * frame + joint);
    switch (joint) {
        case kSpine:
            a.y -= 0.4 * bend;
            break;
        case kChest:
            a.y -= 0.35 * bend;
            break;
        case kNeck:
            a.y -= 0.15 * bend;
            break;
        case kHead:
            a.y -= 0.1 * bend;
            break;
        case kUpperArmL:
            a.y -= 0.8 * bend;
            break;
        case kUpperArmR:
            a.y += 0.8 * bend;
            break;
        default:
            break;
    }
    return a;
}

// A dance in two-second beats: the arms rise in turn, the legs swing, the
// hips turn slowly and the spine sways.
inline Angles dance(int joint, int frame) {
    const double beat = std::sin(2 * kPi * frame / 60.0);
    const double up = 0.5 * (1 + beat);
    Angles a = standing(joint);
    switch (joint) {
        case kHips:
            a.z += 5 * beat;
            a.x += 40 * std::sin(2 * kPi * frame / 480.0);
            break;
        case kSpine:
            a.y += 10 * beat;
            break;
        case kChest:
            a.x += 10 * std::sin(2 * kPi * frame / 120.0);
            break;
        case kUpperArmL:
            a.z += 70 * up;
            break;
        case kUpperArmR:
            a.z -= 70 * (1 - up);
            break;
        case kLowerArmL:
            a.z -= 40 * up;
            break;
        case kLowerArmR:
            a.z += 40 * (1 - up);
            break;
        case kUpperLegL:
            a.y += 15 * beat;
            break;
        case kUpperLegR:
            a.y += 15 * beat;
            break;
        case kLowerLegL:
            a.y -= 20 * up;
            break;
        case kLowerLegR:
            a.y += 20 * (1 - up);
            break;
        default:
            a.x += 2 * std::sin(0.05 * frame + joint);
            break;
    }
    return a;
}

// The hips' position channels: near the origin, about 440 units from their
// OFFSET.
inline void hipsPosition(bool isBow, int frame, int frames, double out[3]) {
    if (isBow) {
        const double s = std::sin(kPi * frame / (frames - 1));
        out[0] = -0.5 + 0.2 * std::sin(frame / 9.0);
        out[1] = 93.5 - 2.0 * s * s;
        out[2] = -9.0 - 6.0 * s * s;
    } else {
        out[0] = 20 * std::sin(2 * kPi * frame / 240.0);
        out[1] = 93.5 - 2 * (1 - std::cos(4 * kPi * frame / 60.0));
        out[2] = -9.0 + 10 * std::sin(2 * kPi * frame / 300.0);
    }
}

inline void put(std::string& out, double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    out += buf;
}

inline std::string hierarchy() {
    std::string out = "HIERARCHY\n";
    int open = 0;  // Blocks open.
    for (const JointRow& j : kJoints) {
        for (; open > j.depth; --open) {
            out += std::string(2 * (open - 1), ' ') + "}\n";
        }
        const std::string pad(2 * j.depth, ' ');
        out += pad + (j.depth == 0 ? "ROOT " : j.name ? "JOINT " : "End Site");
        out += std::string(j.name ? j.name : "") + "\n" + pad + "{\n" + pad + "  OFFSET ";
        for (int k = 0; k < 3; ++k) {
            put(out, j.offset[k]);
            out += k < 2 ? " " : "\n";
        }
        if (j.name) {
            out +=
                pad + "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n";
        }
        ++open;
    }
    for (; open > 0; --open) {
        out += std::string(2 * (open - 1), ' ') + "}\n";
    }
    return out;
}

inline std::string clip(bool isBow, int frames) {
    std::string out =
        hierarchy() + "MOTION\nFrames:\t" + std::to_string(frames) + "\nFrame Time:\t0.0333333\n";
    for (int f = 0; f < frames; ++f) {
        for (int j = 0; j < static_cast<int>(std::size(kJoints)); ++j) {
            if (!kJoints[j].name) {
                continue;
            }
            double p[3] = {kJoints[j].offset[0], kJoints[j].offset[1], kJoints[j].offset[2]};
            if (j == kHips) {
                hipsPosition(isBow, f, frames, p);
            } else if (j == kRoot) {
                p[0] = p[1] = p[2] = 0;
            }
            const Angles a = j == kRoot ? Angles{} : isBow ? bow(j, f, frames) : dance(j, f);
            for (const double v : {p[0], p[1], p[2], a.z, a.x, a.y}) {
                put(out, v);
                out += ' ';
            }
        }
        out.back() = '\n';
    }
    return out;
}

}  // namespace generated

inline bool isGeneratedBvh(const std::string& name) {
    return name == kGeneratedBow || name == kGeneratedDance;
}

// The text of a generated file; empty for any other name.
inline std::string generatedBvhText(const std::string& name) {
    if (name == kGeneratedBow) {
        return generated::clip(true, 128);
    }
    if (name == kGeneratedDance) {
        return generated::clip(false, 1901);
    }
    return "";
}

}  // namespace skeltest
