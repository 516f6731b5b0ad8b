// Property tests: over many random trees (any order in the file, forward
// references included) and random poses, the model agrees with a plain,
// independent computation in double precision.
#include <algorithm>
#include <cstdint>
#include <numeric>
#include <sstream>

#include "TestUtil.h"
#include "skeleton/model/SkeletalModel.h"

namespace {

struct RandomTree {
    std::vector<int> parents;
    std::vector<glm::dvec3> offsets;
    std::string text;
};

// A tree of n joints whose shape ranges from a chain to a star, written to
// .skel text with the joints in a random file order, or with every parent
// before its children.
RandomTree makeTree(std::mt19937& rng, int n, bool shuffled = true) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const double chainBias = u(rng) * 0.5 + 0.5;
    std::vector<int> built(n, -1);  // parent in creation order
    for (int k = 1; k < n; ++k) {
        std::uniform_int_distribution<int> any(0, k - 1);
        built[k] = (u(rng) * 0.5 + 0.5) < chainBias ? k - 1 : any(rng);
    }
    std::vector<int> perm(n);  // creation order -> file index
    std::iota(perm.begin(), perm.end(), 0);
    if (shuffled) {
        std::shuffle(perm.begin(), perm.end(), rng);
    }
    RandomTree t;
    t.parents.assign(n, -1);
    t.offsets.resize(n);
    for (int k = 0; k < n; ++k) {
        t.parents[perm[k]] = built[k] < 0 ? -1 : perm[built[k]];
        // Short, non-zero offsets, rounded so the text is exact.
        glm::dvec3 o(u(rng), u(rng), u(rng));
        o = glm::round(o * 1000.0) / 1000.0;
        if (o == glm::dvec3(0)) {
            o.x = 0.25;
        }
        t.offsets[perm[k]] = o;
    }
    std::ostringstream s;
    for (int i = 0; i < n; ++i) {
        s << t.offsets[i].x << ' ' << t.offsets[i].y << ' ' << t.offsets[i].z << ' ' << t.parents[i]
          << '\n';
    }
    t.text = s.str();
    return t;
}

// Rotation about a unit axis by `degrees`, by Rodrigues' formula.
glm::dmat3 axisAngle(glm::dvec3 axis, double degrees) {
    const double a = degrees * 3.14159265358979323846 / 180.0;
    const double c = std::cos(a), s = std::sin(a);
    const glm::dmat3 k(0, axis.z, -axis.y, -axis.z, 0, axis.x, axis.y, -axis.x, 0);
    return glm::dmat3(1.0) + s * k + (1 - c) * (k * k);
}

// World matrix of joint i: the product of locals from the root down, found by
// walking up the parent links (no stack, no recursion).
glm::dmat4 referenceWorld(const RandomTree& t, const std::vector<glm::dvec3>& angles, int i) {
    glm::dmat4 world(1.0);
    for (int j = i; j >= 0; j = t.parents[j]) {
        const glm::dvec3 a = angles[j];
        const glm::dmat3 r =
            axisAngle({0, 0, 1}, a.z) * axisAngle({0, 1, 0}, a.y) * axisAngle({1, 0, 0}, a.x);
        glm::dmat4 local(r);
        local[3] = glm::dvec4(t.offsets[j], 1.0);
        world = local * world;
    }
    return world;
}

bool isDescendant(const RandomTree& t, int j, int ancestor) {
    for (int k = j; k >= 0; k = t.parents[k]) {
        if (k == ancestor) {
            return true;
        }
    }
    return false;
}

// Loads the tree into m and turns every joint by random angles.
void loadAndPose(const RandomTree& t, std::mt19937& rng,
                 std::uniform_real_distribution<float>& angle, SkeletalModel& m) {
    ASSERT_TRUE(m.loadSkeletonFromText(t.text, "random.skel"));
    for (int i = 0; i < static_cast<int>(t.parents.size()); ++i) {
        ASSERT_TRUE(m.setJointTransform(i, angle(rng), angle(rng), angle(rng)));
    }
}

}  // namespace

// Whatever the file order, each joint's children are exactly the joints that
// name it as their parent, in file order.
TEST(Properties, ChildrenAreTheJointsNamingTheParentInFileOrder) {
    std::mt19937 rng(11);
    for (int trial = 0; trial < 200; ++trial) {
        const bool shuffled = trial % 2 == 0;
        const RandomTree t = makeTree(rng, 1 + static_cast<int>(rng() % 60), shuffled);
        SkeletalModel m;
        ASSERT_TRUE(m.loadSkeletonFromText(t.text, "random.skel"));
        const int n = static_cast<int>(t.parents.size());
        for (int p = 0; p < n; ++p) {
            std::vector<const Joint*> expected;
            for (int c = 0; c < n; ++c) {
                if (t.parents[c] == p) {
                    expected.push_back(&m.joint(c));
                }
            }
            const JointChildren& kids = m.joint(p).children;
            ASSERT_EQ(std::vector<const Joint*>(kids.begin(), kids.end()), expected)
                << "joint " << p << ", trial " << trial << (shuffled ? " (shuffled)" : "");
        }
        ASSERT_EQ(m.rootJoint(), &m.joint(m.rootIndex()));
    }
}

TEST(Properties, RandomTreesAndPosesMatchAnIndependentComputation) {
    std::mt19937 rng(20240215);
    std::uniform_real_distribution<float> angle(-180.0f, 180.0f);
    for (int trial = 0; trial < 1000; ++trial) {
        const int n = 1 + static_cast<int>(rng() % 40);
        const RandomTree t = makeTree(rng, n);
        SkeletalModel m;
        skel::Diagnostic d;
        ASSERT_TRUE(m.loadSkeletonFromText(t.text, "random.skel", &d)) << d.str() << "\n" << t.text;
        ASSERT_EQ(m.jointCount(), static_cast<std::size_t>(n));
        ASSERT_EQ(m.jointMatList.size(), static_cast<std::size_t>(n));
        ASSERT_EQ(m.boneMatList.size(), static_cast<std::size_t>(n - 1));

        std::vector<glm::dvec3> angles(n, glm::dvec3(0));
        for (int i = 0; i < n; ++i) {
            if (rng() % 3 != 0) {
                const glm::vec3 a(angle(rng), angle(rng), angle(rng));
                angles[i] = a;
                ASSERT_TRUE(m.setJointTransform(i, a.x, a.y, a.z));
            }
        }
        const float tol = 1e-4f * static_cast<float>(m.maxDepth() + 1);
        for (int i = 0; i < n; ++i) {
            ASSERT_EQ(m.parent(i), t.parents[i]);
            const glm::mat4 expected(referenceWorld(t, angles, i));
            ASSERT_TRUE(skeltest::near(m.jointMatList[i], expected, tol))
                << "joint " << i << " of trial " << trial;
            // Exactly the parent's world matrix times the joint's transform,
            // however the traversal reached the joint (a call of its own, a
            // leaf's product, or the loop that goes on down a last child).
            const glm::mat4& local = m.joint(i).transform;
            ASSERT_EQ(m.jointMatList[i],
                      (t.parents[i] < 0 ? glm::mat4(1.0f) : m.jointMatList[t.parents[i]]) * local)
                << "joint " << i << " of trial " << trial;
        }
        for (std::size_t k = 0; k < m.boneCount(); ++k) {
            const int c = m.boneChild(k);
            const glm::mat4& b = m.boneMatList[k];
            ASSERT_TRUE(skeltest::allFinite(b));
            ASSERT_TRUE(skeltest::near(glm::vec3(b * glm::vec4(0, 0, -0.5f, 1)),
                                       glm::vec3(m.jointMatList[t.parents[c]][3]), tol));
            ASSERT_TRUE(skeltest::near(glm::vec3(b * glm::vec4(0, 0, 0.5f, 1)),
                                       glm::vec3(m.jointMatList[c][3]), tol));
            ASSERT_NEAR(glm::length(glm::vec3(b * glm::vec4(1, 0, 0, 0))), 0.01f, 1e-6f);
            ASSERT_NEAR(glm::length(glm::vec3(b * glm::vec4(0, 1, 0, 0))), 0.01f, 1e-6f);
            // Exactly the parent's world matrix times the bone's local one,
            // though the model keeps part of that local matrix from the load.
            ASSERT_EQ(b, m.jointMatList[t.parents[c]] * skel::boneLocalMatrix(m.offset(c)))
                << "bone to " << c << " of trial " << trial;
        }
    }
}

TEST(Properties, RotatingAJointMovesExactlyItsDescendants) {
    std::mt19937 rng(99);
    std::uniform_real_distribution<float> angle(-170.0f, 170.0f);
    for (int trial = 0; trial < 1000; ++trial) {
        const int n = 2 + static_cast<int>(rng() % 30);
        const RandomTree t = makeTree(rng, n);
        SkeletalModel m;
        ASSERT_NO_FATAL_FAILURE(loadAndPose(t, rng, angle, m));
        const auto before = m.jointMatList;
        const auto bonesBefore = m.boneMatList;
        const int i = static_cast<int>(rng() % n);
        // A rotation of at least 10 degrees about some axis.
        ASSERT_TRUE(m.setJointTransform(i, m.jointAngles(i).x + 25.0f, m.jointAngles(i).y,
                                        m.jointAngles(i).z));
        for (int j = 0; j < n; ++j) {
            const glm::vec3 p0(before[j][3]), p1(m.jointMatList[j][3]);
            if (j == i) {
                ASSERT_TRUE(skeltest::near(p0, p1, 1e-5f)) << "the joint itself stays put";
                ASSERT_NE(before[j], m.jointMatList[j]) << "but turns";
            } else if (isDescendant(t, j, i)) {
                ASSERT_GT(glm::length(p1 - p0), 1e-5f) << "descendant " << j << " of " << i;
            } else {
                ASSERT_EQ(before[j], m.jointMatList[j]) << "non-descendant " << j << " of " << i;
            }
        }
        for (std::size_t k = 0; k < m.boneCount(); ++k) {
            const int c = m.boneChild(k);
            if (!isDescendant(t, t.parents[c], i)) {
                ASSERT_EQ(bonesBefore[k], m.boneMatList[k]) << "bone to " << c;
            }
        }
    }
}

TEST(Properties, PosesRoundTripThroughPoseFiles) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> angle(-360.0f, 360.0f);
    for (int trial = 0; trial < 1000; ++trial) {
        const int n = 1 + static_cast<int>(rng() % 20);
        const RandomTree t = makeTree(rng, n);
        SkeletalModel m;
        ASSERT_NO_FATAL_FAILURE(loadAndPose(t, rng, angle, m));
        skel::Pose back;
        skel::Diagnostic d;
        ASSERT_TRUE(skel::parsePose(skel::formatPose(m.pose()), "r.pose", n, back, d)) << d.str();
        ASSERT_EQ(back, m.pose());
        const auto posed = m.jointMatList;
        SkeletalModel fresh;
        ASSERT_TRUE(fresh.loadSkeletonFromText(t.text, "random.skel"));
        ASSERT_TRUE(fresh.applyPose(back));
        ASSERT_EQ(fresh.jointMatList, posed);
    }
}

// The assignment's two recursions, each called on its own from the root with
// an empty stack, give exactly what computeTransforms() gives.
TEST(Properties, TheTwoAssignmentRecursionsMatchComputeTransforms) {
    std::mt19937 rng(515);
    std::uniform_real_distribution<float> angle(-180.0f, 180.0f);
    for (int trial = 0; trial < 1000; ++trial) {
        const int n = 1 + static_cast<int>(rng() % 40);
        const RandomTree t = makeTree(rng, n);
        SkeletalModel m;
        ASSERT_NO_FATAL_FAILURE(loadAndPose(t, rng, angle, m));
        const std::vector<glm::mat4> joints = m.jointMatList;
        const std::vector<glm::mat4> bones = m.boneMatList;
        const Joint* root = m.rootJoint();

        std::fill(m.jointMatList.begin(), m.jointMatList.end(), glm::mat4(0.0f));
        std::fill(m.boneMatList.begin(), m.boneMatList.end(), glm::mat4(0.0f));
        m.computeJointTransforms(root, MatrixStack());
        ASSERT_EQ(m.jointMatList, joints) << "trial " << trial;
        ASSERT_EQ(m.boneMatList, std::vector<glm::mat4>(bones.size(), glm::mat4(0.0f)));

        std::fill(m.jointMatList.begin(), m.jointMatList.end(), glm::mat4(0.0f));
        m.computeBoneTransforms(root, MatrixStack());
        ASSERT_EQ(m.boneMatList, bones) << "trial " << trial;
        ASSERT_EQ(m.jointMatList, std::vector<glm::mat4>(joints.size(), glm::mat4(0.0f)));
    }
}

// Loading another skeleton into the same model, and moving the model, keeps
// each bone the parent's world matrix times boneLocalMatrix of the child's
// offset.
TEST(Properties, BonesFollowEveryLoadAndMove) {
    std::mt19937 rng(2026);
    std::uniform_real_distribution<float> angle(-180.0f, 180.0f);
    SkeletalModel m;
    for (int trial = 0; trial < 200; ++trial) {
        const RandomTree t = makeTree(rng, 1 + static_cast<int>(rng() % 40));
        ASSERT_NO_FATAL_FAILURE(loadAndPose(t, rng, angle, m));
        SkeletalModel moved = std::move(m);
        for (std::size_t k = 0; k < moved.boneCount(); ++k) {
            const int c = moved.boneChild(k);
            ASSERT_EQ(moved.boneMatList[k],
                      moved.jointMatList[moved.parent(c)] * skel::boneLocalMatrix(moved.offset(c)))
                << "bone to " << c << " of trial " << trial;
        }
        m = std::move(moved);
    }
}
