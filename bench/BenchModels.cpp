#include "BenchModels.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>

#include "skeleton/model/Channels.h"

namespace skelbench {

namespace {
const int kParents[13] = {-1, 0, 1, 2, 3, 4, 2, 6, 7, 0, 9, 0, 11};
const float kOffsets[13][3] = {{0, 0, 0},           {0, -0.12f, 0},      {0, -0.26f, 0},
                               {-0.08f, -0.02f, 0}, {0, -0.22f, 0.015f}, {0, -0.22f, -0.015f},
                               {0.08f, -0.02f, 0},  {0, -0.22f, 0.015f}, {0, -0.22f, -0.015f},
                               {-0.15f, -0.13f, 0}, {-0.05f, -0.34f, 0}, {0.15f, -0.13f, 0},
                               {0.05f, -0.34f, 0}};

void line(std::string& out, float x, float y, float z, int parent) {
    char buf[96];
    const int n = std::snprintf(buf, sizeof buf, "%.4g %.4g %.4g %d\n", x, y, z, parent);
    out.append(buf, static_cast<std::size_t>(n));
}
}  // namespace

std::string humanCrowd(int figures) {
    std::string text;
    text.reserve(static_cast<std::size_t>(figures) * 13 * 26 + 32);
    line(text, 0, 0, 0.5f, -1);
    const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(figures))));
    const float scale = 1.0f / static_cast<float>(side);
    for (int f = 0; f < figures; ++f) {
        const int base = 1 + f * 13;
        const float gx =
            (static_cast<float>(f % side) + 0.5f) * 1.6f / static_cast<float>(side) - 0.8f;
        const float gy =
            (static_cast<float>(f / side) + 0.5f) * 1.2f / static_cast<float>(side) - 0.6f;
        for (int k = 0; k < 13; ++k) {
            if (kParents[k] < 0) {
                line(text, gx, gy + 0.5f * scale, 0, 0);
            } else {
                line(text, kOffsets[k][0] * scale, kOffsets[k][1] * scale, kOffsets[k][2] * scale,
                     base + kParents[k]);
            }
        }
    }
    return text;
}

std::string chain(int n) {
    std::string text;
    line(text, 0, 0, 0, -1);
    for (int i = 1; i < n; ++i) {
        line(text, 0.0001f, 0.0001f, 0, i - 1);
    }
    return text;
}

namespace {
// cmu_01_01_zyx.bvh's joints in file order: parent, offset, and whether the
// joint is an End Site.
struct CmuJoint {
    int parent;
    float x, y, z;
    bool endSite;
};
const CmuJoint kCmu[38] = {
    {-1, 0, 0, 0, false},
    {0, 0, 0, 0, false},
    {1, 1.36306f, -1.79463f, 0.83929f, false},
    {2, 2.44811f, -6.72613f, 0, false},
    {3, 2.5622f, -7.03959f, 0, false},
    {4, 0.15764f, -0.43311f, 2.32255f, false},
    {5, 0, 0, 1.18966f, true},
    {0, 0, 0, 0, false},
    {7, -1.30552f, -1.79463f, 0.83929f, false},
    {8, -2.54253f, -6.98555f, 0, false},
    {9, -2.56826f, -7.05623f, 0, false},
    {10, -0.16473f, -0.45259f, 2.36315f, false},
    {11, 0, 0, 1.21082f, true},
    {0, 0, 0, 0, false},
    {13, 0.02827f, 2.03559f, -0.19338f, false},
    {14, 0.05672f, 2.04885f, -0.04275f, false},
    {15, 0, 0, 0, false},
    {16, -0.05417f, 1.74624f, 0.17202f, false},
    {17, 0.10407f, 1.76136f, -0.12397f, false},
    {18, 0.0372f, 1.77044f, -0.06241f, true},
    {15, 0, 0, 0, false},
    {20, 3.36241f, 1.20089f, -0.31121f, false},
    {21, 4.983f, 0, 0, false},
    {22, 3.48356f, 0, 0, false},
    {23, 0, 0, 0, false},
    {24, 0.71526f, 0, 0, false},
    {25, 0.57666f, 0, 0, true},
    {23, 0, 0, 0, false},
    {27, 0.58547f, 0, 0.58547f, true},
    {15, 0, 0, 0, false},
    {29, -3.1366f, 1.37405f, -0.40465f, false},
    {30, -5.2419f, 0, 0, false},
    {31, -3.44417f, 0, 0, false},
    {32, 0, 0, 0, false},
    {33, -0.62253f, 0, 0, false},
    {34, -0.5019f, 0, 0, true},
    {32, 0, 0, 0, false},
    {36, -0.50956f, 0, 0.50956f, true},
};

skel::ChannelList channelsOf(std::initializer_list<skel::Channel> channels) {
    skel::ChannelList list;
    for (const skel::Channel c : channels) {
        list.list[list.count++] = c;
    }
    return list;
}
}  // namespace

Motion cmuShapedMotion() {
    using skel::Channel;
    Motion m;
    skel::SkelData& d = m.data;
    const skel::ChannelList root =
        channelsOf({Channel::kXposition, Channel::kYposition, Channel::kZposition,
                    Channel::kZrotation, Channel::kYrotation, Channel::kXrotation});
    const skel::ChannelList joint =
        channelsOf({Channel::kZrotation, Channel::kYrotation, Channel::kXrotation});
    int channels = 0;
    for (int i = 0; i < 38; ++i) {
        const CmuJoint& j = kCmu[i];
        d.offsets.emplace_back(j.x, j.y, j.z);
        d.parents.push_back(j.parent);
        d.lines.push_back(i + 1);
        d.depths.push_back(j.parent < 0 ? 0 : d.depths[static_cast<std::size_t>(j.parent)] + 1);
        d.maxDepth = std::max(d.maxDepth, d.depths.back());
        d.names.push_back(j.endSite ? "End Site" : "joint" + std::to_string(i));
        d.channels.push_back(j.endSite ? skel::ChannelList{} : i == 0 ? root : joint);
        d.endSites.push_back(j.endSite ? 1 : 0);
        channels += d.channels.back().count;
    }
    d.root = 0;
    skel::Clip& c = m.clip;
    c.frameTime = 1.0 / 120.0;
    c.frameCount = 2752;
    c.channelCount = channels;
    c.values.reserve(static_cast<std::size_t>(c.frameCount) * static_cast<std::size_t>(channels));
    for (int f = 0; f < c.frameCount; ++f) {
        const float t = static_cast<float>(f) * 0.05f;
        for (int k = 0; k < channels; ++k) {
            const float phase = static_cast<float>(k) * 0.7f;
            // Positions (the root's first three) in model units, the rest in degrees.
            c.values.push_back(k < 3 ? 10.0f * std::sin(0.1f * t + phase) + (k == 1 ? 17.0f : 0.0f)
                                     : 40.0f * std::sin(t + phase));
        }
    }
    return m;
}

}  // namespace skelbench
