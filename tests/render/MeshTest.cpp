// Sphere and cylinder generation: exact counts, every vertex on the surface,
// unit outward normals, triangles wound counter-clockwise from outside.
#include "render/Mesh.h"

#include <glm/geometric.hpp>

#include "TestUtil.h"

using skel::render::MeshData;

namespace {

// Every triangle's geometric normal points the way of its vertices' normals
// (outward), and no index is out of range.
void expectOutwardWinding(const MeshData& m) {
    ASSERT_EQ(m.indices.size() % 3, 0u);
    for (std::size_t t = 0; t < m.indices.size(); t += 3) {
        for (int k = 0; k < 3; ++k) {
            ASSERT_LT(m.indices[t + k], m.vertices.size());
        }
        const glm::vec3 a = m.vertices[m.indices[t]].position;
        const glm::vec3 b = m.vertices[m.indices[t + 1]].position;
        const glm::vec3 c = m.vertices[m.indices[t + 2]].position;
        const glm::vec3 n = glm::cross(b - a, c - a);
        ASSERT_GT(glm::length(n), 0.0f) << "degenerate triangle " << t / 3;
        const glm::vec3 avg = m.vertices[m.indices[t]].normal +
                              m.vertices[m.indices[t + 1]].normal +
                              m.vertices[m.indices[t + 2]].normal;
        ASSERT_GT(glm::dot(n, avg), 0.0f) << "triangle " << t / 3 << " faces inward";
    }
}

}  // namespace

TEST(Sphere, ExactCounts) {
    for (const auto& [slices, stacks] : {std::pair{3, 2}, {8, 5}, {24, 13}, {56, 29}}) {
        const MeshData m = skel::render::makeSphere(slices, stacks);
        EXPECT_EQ(m.vertices.size(), static_cast<std::size_t>((stacks + 1) * (slices + 1)));
        EXPECT_EQ(m.indices.size(), static_cast<std::size_t>(3 * 2 * slices * (stacks - 1)));
    }
}

TEST(Sphere, VerticesOnTheUnitSphereWithRadialNormals) {
    const MeshData m = skel::render::makeSphere(24, 13);
    for (const auto& v : m.vertices) {
        EXPECT_NEAR(glm::length(v.position), 1.0f, 1e-6f);
        EXPECT_TRUE(skeltest::near(v.normal, v.position, 1e-6f));
    }
    expectOutwardWinding(m);
}

TEST(Sphere, ReachesBothPoles) {
    const MeshData m = skel::render::makeSphere(8, 5);
    float lo = 1, hi = -1;
    for (const auto& v : m.vertices) {
        lo = std::min(lo, v.position.z);
        hi = std::max(hi, v.position.z);
    }
    EXPECT_FLOAT_EQ(hi, 1.0f);
    EXPECT_FLOAT_EQ(lo, -1.0f);
}

TEST(Cylinder, ExactCounts) {
    for (const int slices : {3, 6, 12, 28}) {
        const MeshData m = skel::render::makeCylinder(slices);
        EXPECT_EQ(m.vertices.size(), static_cast<std::size_t>(4 * slices + 6));
        EXPECT_EQ(m.indices.size(), static_cast<std::size_t>(3 * 4 * slices));
    }
}

TEST(Cylinder, IsTheAssignmentsUnitCylinder) {
    const MeshData m = skel::render::makeCylinder(12);
    for (const auto& v : m.vertices) {
        const float r = glm::length(glm::vec2(v.position));
        ASSERT_TRUE(std::abs(v.position.z) == 0.5f) << "z must be -0.5 or 0.5";
        if (v.normal.z == 0.0f) {
            // Side: on the radius-1 wall, normal radial.
            EXPECT_NEAR(r, 1.0f, 1e-6f);
            EXPECT_TRUE(skeltest::near(v.normal, glm::vec3(glm::vec2(v.position), 0), 1e-6f));
        } else {
            // Cap: within the disc, normal along the axis, away from the centre.
            EXPECT_LE(r, 1.0f + 1e-6f);
            EXPECT_EQ(v.normal, glm::vec3(0, 0, v.position.z < 0 ? -1.0f : 1.0f));
        }
    }
    expectOutwardWinding(m);
}

TEST(Detail, CoarsestLevelWithinTheOutlineError) {
    using skel::render::kSliceLevels;
    EXPECT_EQ(skel::render::detailLevel(0.5f), 0);
    EXPECT_EQ(skel::render::detailLevel(1e6f), static_cast<int>(kSliceLevels.size()) - 1);
    int last = 0;
    for (float r = 0.1f; r < 2000.0f; r *= 1.05f) {
        const int level = skel::render::detailLevel(r);
        EXPECT_GE(level, last) << "more pixels never means less detail";
        last = level;
        const auto error = [r](int slices) {
            return r * (1.0f - std::cos(3.14159265f / static_cast<float>(slices)));
        };
        if (level + 1 < static_cast<int>(kSliceLevels.size())) {
            EXPECT_LE(error(kSliceLevels[level]), skel::render::kMaxOutlineErrorPx) << r;
        }
        if (level > 0) {
            EXPECT_GT(error(kSliceLevels[level - 1]), skel::render::kMaxOutlineErrorPx)
                << "a coarser level would have done for radius " << r;
        }
    }
}
