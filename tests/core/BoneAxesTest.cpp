// BoneAxes: every kernel this CPU can run gives the first two columns of
// boneLocalMatrix(offset), bit for bit, for bones of every kind - ordinary,
// along z (the other reference vector), on either side of the test between
// the two, zero, tiny and huge - and for any count, so for every tail.
#include "BoneAxes.h"

#include <cstring>
#include <random>
#include <vector>

#include "TestUtil.h"
#include "skeleton/SkeletalModel.h"

namespace {

// A bone offset of any kind the format allows (|coordinate| <= 1e6).
glm::vec3 anyOffset(std::mt19937& rng) {
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    const glm::vec3 o(u(rng), u(rng), u(rng));
    switch (rng() % 9) {
        case 0:
            return glm::vec3(0.0f);
        case 1:  // Along z, either way, zeros of either sign beside it.
            return glm::vec3(rng() % 2 ? 0.0f : -0.0f, rng() % 2 ? 0.0f : -0.0f, o.z);
        case 2:  // Near z: |(a, b)|^2 about 1e-8 |o|^2, the test between the cases.
            return glm::vec3(o.x * 1e-4f, o.y * 1e-4f, 1.0f);
        case 3:  // Tiny: squares that are denormal or flush to zero.
            return o * 1e-20f;
        case 4:
            return o * 1e6f;
        case 5:  // On an axis.
            return glm::vec3(o.x, 0.0f, 0.0f);
        default:
            return o;
    }
}

bool sameBits(const skel::BoneAxes& a, const skel::BoneAxes& b) {
    return std::memcmp(&a, &b, sizeof(skel::BoneAxes)) == 0;
}

skel::BoneAxes reference(const glm::vec3& offset) {
    const glm::mat4 bone = skel::boneLocalMatrix(offset);
    return {glm::vec3(bone[0]), glm::vec3(bone[1])};
}

}  // namespace

TEST(BoneAxes, EveryKernelGivesBoneLocalMatrixsAxesExactly) {
    int count = 0;
    const skel::detail::BoneAxesKernel* kernels = skel::detail::boneAxesKernels(&count);
    ASSERT_GE(count, 1);
    EXPECT_STREQ(kernels[count - 1].name, "scalar");
    std::mt19937 rng(5);
    std::vector<glm::vec3> offsets(20'000);
    for (glm::vec3& o : offsets) {
        o = anyOffset(rng);
    }
    // Each case of boneLocalMatrix is met many times.
    int zero = 0, alongZ = 0, general = 0;
    for (const glm::vec3& o : offsets) {
        const float s2 = o.x * o.x + o.y * o.y;
        const float d2 = s2 + o.z * o.z;
        (d2 > 0.0f ? (s2 >= 1e-8f * d2 ? general : alongZ) : zero) += 1;
    }
    EXPECT_GT(zero, 1000);
    EXPECT_GT(alongZ, 1000);
    EXPECT_GT(general, 10000);
    for (int k = 0; k < count; ++k) {
        if (!kernels[k].supported) {
            continue;
        }
        SCOPED_TRACE(kernels[k].name);
        std::vector<skel::BoneAxes> out(offsets.size());
        kernels[k].fn(offsets.data(), offsets.size(), out.data());
        for (std::size_t i = 0; i < offsets.size(); ++i) {
            ASSERT_TRUE(sameBits(out[i], reference(offsets[i])))
                << "bone " << i << " at (" << offsets[i].x << ", " << offsets[i].y << ", "
                << offsets[i].z << ")";
        }
        // Every count up to three blocks of eight: each tail, and nothing
        // written past the end.
        for (std::size_t n = 0; n <= 24; ++n) {
            std::vector<skel::BoneAxes> part(n + 1, {glm::vec3(7.0f), glm::vec3(7.0f)});
            kernels[k].fn(offsets.data() + 3, n, part.data());
            for (std::size_t i = 0; i < n; ++i) {
                ASSERT_TRUE(sameBits(part[i], reference(offsets[3 + i]))) << n << " bones, " << i;
            }
            EXPECT_EQ(part[n].x, glm::vec4(7.0f, 7.0f, 7.0f, 0.0f)) << n << " bones";
        }
    }
}

TEST(BoneAxes, TheLoadKeepsTheAxesOfEachBone) {
    // makeBoneAxes is what a load runs; the model's bones are what it made.
    std::mt19937 rng(6);
    std::vector<glm::vec3> offsets(37);
    for (glm::vec3& o : offsets) {
        o = anyOffset(rng);
    }
    std::vector<skel::BoneAxes> out(offsets.size());
    skel::detail::makeBoneAxes(offsets.data(), offsets.size(), out.data());
    for (std::size_t i = 0; i < offsets.size(); ++i) {
        EXPECT_TRUE(sameBits(out[i], reference(offsets[i]))) << i;
    }
}
