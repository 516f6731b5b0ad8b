// nearestRotationDegrees: the channel values of a rotation, nearest the
// previous ones, for every rotation order and channel count.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <random>
#include <vector>

#include "ChannelLists.h"
#include "skeleton/model/Channels.h"

using skel::Channel;
using skel::ChannelList;

namespace {

ChannelList rotations(const std::vector<int>& axes) {
    return skeltest::rotationChannels(axes);
}

// The six orders of three rotation axes.
std::vector<std::vector<int>> allOrders() {
    std::vector<int> axes = {0, 1, 2};
    std::vector<std::vector<int>> orders;
    do {
        orders.push_back(axes);
    } while (std::next_permutation(axes.begin(), axes.end()));
    return orders;
}

float maxDifference(const glm::mat3& a, const glm::mat3& b) {
    float d = 0.0f;
    for (int c = 0; c < 3; ++c) {
        for (int r = 0; r < 3; ++r) {
            d = std::max(d, std::abs(a[c][r] - b[c][r]));
        }
    }
    return d;
}

double distance(const glm::vec3& a, const glm::vec3& b) {
    const glm::dvec3 d = glm::dvec3(a) - glm::dvec3(b);
    return std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
}

// Every equivalent of `angles` for three axes in order i, j, k that we can
// enumerate: both Euler solutions, each angle plus -3..3 turns.
std::vector<glm::vec3> equivalents(const glm::vec3& angles, const std::vector<int>& order) {
    glm::vec3 other = angles;
    other[order[0]] += 180.0f;
    other[order[1]] = 180.0f - other[order[1]];
    other[order[2]] += 180.0f;
    std::vector<glm::vec3> all;
    for (const glm::vec3& base : {angles, other}) {
        for (int a = -3; a <= 3; ++a) {
            for (int b = -3; b <= 3; ++b) {
                for (int c = -3; c <= 3; ++c) {
                    all.push_back(base + 360.0f * glm::vec3(a, b, c));
                }
            }
        }
    }
    return all;
}

}  // namespace

TEST(NearestRotation, WithoutRotationChannelsIsZero) {
    ChannelList positions;
    positions.list = {Channel::kXposition, Channel::kYposition, Channel::kZposition};
    positions.count = 3;
    const glm::mat3 r = skel::rotationDegrees(skel::skelChannels(), {10, 20, 30});
    EXPECT_EQ(skel::nearestRotationDegrees(positions, r, {5, 6, 7}), glm::vec3(0.0f));
    EXPECT_EQ(skel::nearestRotationDegrees(ChannelList{}, r, {5, 6, 7}), glm::vec3(0.0f));
}

TEST(NearestRotation, ThreeAxesEveryOrderIsExactAndNearest) {
    std::mt19937 rng(32);
    std::uniform_real_distribution<float> angle(-180.0f, 180.0f);
    std::uniform_real_distribution<float> previous(-720.0f, 720.0f);
    for (const std::vector<int>& order : allOrders()) {
        const ChannelList channels = rotations(order);
        for (int trial = 0; trial < 300; ++trial) {
            const glm::vec3 made(angle(rng), angle(rng), angle(rng));
            const glm::mat3 r = skel::rotationDegrees(channels, made);
            const glm::vec3 prev(previous(rng), previous(rng), previous(rng));
            const glm::vec3 got = skel::nearestRotationDegrees(channels, r, prev);
            ASSERT_LE(maxDifference(skel::rotationDegrees(channels, got), r), 1e-5f)
                << channels.rotationOrder() << " trial " << trial << " made " << made.x << " "
                << made.y << " " << made.z << " got " << got.x << " " << got.y << " " << got.z;
            const double mine = distance(got, prev);
            for (const glm::vec3& e : equivalents(made, order)) {
                ASSERT_LE(mine, distance(e, prev) + 1e-3)
                    << channels.rotationOrder() << " trial " << trial << ": (" << e.x << " " << e.y
                    << " " << e.z << ") is nearer than (" << got.x << " " << got.y << " " << got.z
                    << ")";
            }
        }
    }
}

TEST(NearestRotation, GivesBackThePreviousValuesOfTheSameRotation) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> angle(-500.0f, 500.0f);
    for (const std::vector<int>& order : allOrders()) {
        const ChannelList channels = rotations(order);
        for (int trial = 0; trial < 100; ++trial) {
            glm::vec3 made(angle(rng), angle(rng), angle(rng));
            made[order[1]] = std::fmod(made[order[1]], 80.0f);  // Away from gimbal lock.
            const glm::vec3 got =
                skel::nearestRotationDegrees(channels, skel::rotationDegrees(channels, made), made);
            EXPECT_LE(distance(got, made), 2e-3) << channels.rotationOrder();
        }
    }
}

TEST(NearestRotation, GimbalLockSplitsTheOuterAnglesFromThePrevious) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> angle(-180.0f, 180.0f);
    for (const std::vector<int>& order : allOrders()) {
        const ChannelList channels = rotations(order);
        for (const float middle : {90.0f, -90.0f}) {
            for (int trial = 0; trial < 50; ++trial) {
                glm::vec3 made(angle(rng), angle(rng), angle(rng));
                made[order[1]] = middle;
                const glm::mat3 r = skel::rotationDegrees(channels, made);
                const glm::vec3 prev = made + glm::vec3(angle(rng), angle(rng), angle(rng)) * 0.2f;
                const glm::vec3 got = skel::nearestRotationDegrees(channels, r, prev);
                ASSERT_LE(maxDifference(skel::rotationDegrees(channels, got), r), 1e-5f)
                    << channels.rotationOrder();
                for (const glm::vec3& e : equivalents(made, order)) {
                    ASSERT_LE(distance(got, prev), distance(e, prev) + 1e-3)
                        << channels.rotationOrder();
                }
            }
        }
    }
}

TEST(NearestRotation, ASlowTurnNeverJumps) {
    // A rotation turned a degree at a time about a fixed axis: each result
    // fed back as the previous values never changes an angle by 180 or more.
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    for (const std::vector<int>& order : allOrders()) {
        const ChannelList channels = rotations(order);
        const glm::vec3 axis = glm::normalize(glm::vec3(u(rng), u(rng), u(rng)));
        glm::vec3 prev(0.0f);
        for (int step = 1; step <= 720; ++step) {
            const float t = glm::radians(static_cast<float>(step));
            const glm::mat3 k(0, axis.z, -axis.y, -axis.z, 0, axis.x, axis.y, -axis.x, 0);
            const glm::mat3 r = glm::mat3(1.0f) + std::sin(t) * k + (1 - std::cos(t)) * (k * k);
            const glm::vec3 got = skel::nearestRotationDegrees(channels, r, prev);
            ASSERT_LE(maxDifference(skel::rotationDegrees(channels, got), r), 1e-5f);
            for (int a = 0; a < 3; ++a) {
                ASSERT_LT(std::abs(got[a] - prev[a]), 180.0f)
                    << channels.rotationOrder() << " step " << step;
            }
            prev = got;
        }
    }
}

TEST(NearestRotation, OneAxisIsTheAngleAboutIt) {
    for (int axis = 0; axis < 3; ++axis) {
        const ChannelList channels = rotations({axis});
        for (const float a : {-170.0f, -30.0f, 0.0f, 45.0f, 179.0f}) {
            glm::vec3 made(0.0f);
            made[axis] = a;
            const glm::mat3 r = skel::rotationDegrees(channels, made);
            glm::vec3 prev(0.0f);
            prev[axis] = 720.0f;
            const glm::vec3 got = skel::nearestRotationDegrees(channels, r, prev);
            EXPECT_NEAR(got[axis], a + 720.0f, 1e-3f);
            EXPECT_EQ(got[(axis + 1) % 3], 0.0f);
            EXPECT_EQ(got[(axis + 2) % 3], 0.0f);
        }
        // A rotation with a little about the other axes: the angle about this one.
        glm::vec3 mixed(3.0f);
        mixed[axis] = 40.0f;
        const glm::vec3 got = skel::nearestRotationDegrees(
            channels, skel::rotationDegrees(skel::skelChannels(), mixed), glm::vec3(0.0f));
        EXPECT_NEAR(got[axis], 40.0f, 1.0f);
    }
}

TEST(NearestRotation, TwoAxesExactWhenRepresentableAndElseTheBestFit) {
    std::mt19937 rng(9);
    std::uniform_real_distribution<float> angle(-180.0f, 180.0f);
    for (const std::vector<int>& order : allOrders()) {
        const ChannelList channels = rotations({order[0], order[1]});
        for (int trial = 0; trial < 100; ++trial) {
            glm::vec3 made(0.0f);
            made[order[0]] = angle(rng);
            made[order[1]] = angle(rng);
            const glm::mat3 r = skel::rotationDegrees(channels, made);
            const glm::vec3 got = skel::nearestRotationDegrees(channels, r, made);
            ASSERT_LE(maxDifference(skel::rotationDegrees(channels, got), r), 1e-5f)
                << channels.rotationOrder();
            EXPECT_EQ(got[order[2]], 0.0f);
        }
        // Any rotation: no sampled pair of angles is nearer in the Frobenius norm.
        for (int trial = 0; trial < 20; ++trial) {
            const glm::mat3 r =
                skel::rotationDegrees(rotations(order), {angle(rng), angle(rng), angle(rng)});
            const glm::vec3 got = skel::nearestRotationDegrees(channels, r, glm::vec3(0.0f));
            const auto frobenius = [&](const glm::vec3& a) {
                const glm::mat3 d = skel::rotationDegrees(channels, a) - r;
                float s = 0;
                for (int c = 0; c < 3; ++c) {
                    s += glm::dot(d[c], d[c]);
                }
                return s;
            };
            const float mine = frobenius(got);
            for (int sample = 0; sample < 500; ++sample) {
                glm::vec3 other(0.0f);
                other[order[0]] = angle(rng);
                other[order[1]] = angle(rng);
                ASSERT_LE(mine, frobenius(other) + 1e-4f) << channels.rotationOrder();
            }
        }
    }
}

TEST(NearestRotation, PositionChannelsAreSkipped) {
    ChannelList root;  // A BVH root: Xposition Yposition Zposition Zrotation Xrotation Yrotation.
    root.list = {Channel::kXposition, Channel::kYposition, Channel::kZposition,
                 Channel::kZrotation, Channel::kXrotation, Channel::kYrotation};
    root.count = 6;
    const glm::vec3 made(10, -20, 30);
    const glm::vec3 got =
        skel::nearestRotationDegrees(root, skel::rotationDegrees(root, made), glm::vec3(0.0f));
    EXPECT_LE(distance(got, made), 1e-3);
}
