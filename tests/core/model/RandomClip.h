// Clips for the clip-operation and layer tests: random layouts and values,
// the real files' clips, and the rotation a row's channels make.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/gtc/quaternion.hpp>
#include <random>
#include <string>
#include <vector>

#include "ModelLoad.h"
#include "skeleton/model/ClipOps.h"
#include "skeleton/model/SkeletalModel.h"

namespace skeltest {

// A layout of `joints` joints with random channels: each joint one to three
// rotation channels in a random order, and position channels on some.
inline skel::ClipLayout randomLayout(std::mt19937& rng, int joints) {
    skel::ClipLayout layout;
    for (int j = 0; j < joints; ++j) {
        skel::ChannelList c;
        if (j == 0 || rng() % 5 == 0) {
            for (int a = 0; a < 3; ++a) {
                c.list[c.count++] = static_cast<skel::Channel>(a);
            }
        }
        std::array<int, 3> axes{0, 1, 2};
        std::shuffle(axes.begin(), axes.end(), rng);
        const int rotations = rng() % 4 == 0 ? 1 + static_cast<int>(rng() % 2) : 3;
        for (int k = 0; k < rotations; ++k) {
            c.list[c.count++] = static_cast<skel::Channel>(3 + axes[k]);
        }
        layout.push_back(c);
    }
    return layout;
}

// A clip of the layout: angles in (-180, 180), positions in (-50, 50).
inline skel::Clip randomClip(std::mt19937& rng, const skel::ClipLayout& layout, int frames) {
    std::uniform_real_distribution<float> angle(-180.0f, 180.0f), position(-50.0f, 50.0f);
    skel::Clip clip;
    clip.frameTime = 1.0 / 30.0;
    clip.frameCount = frames;
    clip.channelCount = skel::channelCount(layout);
    for (int f = 0; f < frames; ++f) {
        for (const skel::ChannelList& c : layout) {
            for (const skel::Channel ch : c) {
                clip.values.push_back(skel::isRotation(ch) ? angle(rng) : position(rng));
            }
        }
    }
    return clip;
}

// The real BVH files of tests/data/bvh that the clip tests run over.
inline std::vector<std::string> realClips() {
    return {"cmu_01_01_zyx.bvh",     "mixamo_colon_names_zyx.bvh",   "mocapbank_crlf_zxy.bvh",
            "walk01_zxy.bvh",        "pymo_walk_xyz_rootoffset.bvh", "sinusoidal_tiny_xyz.bvh",
            "pfnn_rest_crlf_zyx.bvh"};
}

// Joint j's rotation in a row of the layout, as a quaternion.
inline glm::dquat rowRotation(const skel::ClipLayout& layout, const float* row, int j) {
    for (int k = 0; k < j; ++k) {
        row += layout[k].count;
    }
    glm::vec3 translation(0.0f), degrees(0.0f);
    skel::readChannelValues(layout[j], row, translation, degrees);
    return glm::normalize(glm::dquat(glm::dmat3(skel::rotationDegrees(layout[j], degrees))));
}

// True when a joint has all three rotation channels (so that any rotation is
// exact in its channels; with one or two, a rotation is projected).
inline bool threeRotations(const skel::ChannelList& c) {
    return c.has(skel::Channel::kXrotation) && c.has(skel::Channel::kYrotation) &&
           c.has(skel::Channel::kZrotation);
}

// The angle between two rotations, in degrees.
inline double angleBetween(const glm::dquat& a, const glm::dquat& b) {
    const double d = std::min(1.0, std::abs(glm::dot(a, b)));
    return 2.0 * std::acos(d) * 180.0 / 3.14159265358979323846;
}

}  // namespace skeltest
