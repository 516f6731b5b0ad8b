// Mat4Product: every kernel this CPU can run gives glm's own product, bit for
// bit, on random matrices (zeros of both signs, tiny and large magnitudes
// included), and the bone kernel gives glm's a * boneLocalMatrix(offset).
#include "skeleton/Mat4Product.h"

#include <cstring>
#include <random>
#include <string>

#include "TestUtil.h"
#include "skeleton/SkeletalModel.h"

namespace {

bool sameBits(const glm::mat4& a, const glm::mat4& b) {
    return std::memcmp(&a, &b, sizeof(glm::mat4)) == 0;
}

// A float of any finite kind: mostly ordinary, sometimes +0, -0, exactly one,
// very small (denormal) or very large.
float anyFloat(std::mt19937& rng) {
    std::uniform_real_distribution<float> u(-4.0f, 4.0f);
    switch (rng() % 10) {
        case 0:
            return 0.0f;
        case 1:
            return -0.0f;
        case 2:
            return 1.0f;
        case 3:
            return u(rng) * 1e-39f;
        case 4:
            return u(rng) * 1e30f;
        default:
            return u(rng);
    }
}

glm::mat4 anyMatrix(std::mt19937& rng) {
    glm::mat4 m;
    for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) {
            m[c][r] = anyFloat(rng);
        }
    }
    return m;
}

std::vector<skel::Mat4Kernel> runnableKernels() {
    int n = 0;
    const skel::Mat4Kernel* list = skel::mat4Kernels(&n);
    std::vector<skel::Mat4Kernel> out;
    for (int i = 0; i < n; ++i) {
        if (list[i].supported) {
            out.push_back(list[i]);
        }
    }
    return out;
}

}  // namespace

TEST(Mat4Product, TheListEndsWithGlmWhichEveryCpuRuns) {
    int n = 0;
    const skel::Mat4Kernel* list = skel::mat4Kernels(&n);
    ASSERT_GE(n, 1);
    EXPECT_EQ(std::string(list[n - 1].name), "glm");
    EXPECT_TRUE(list[n - 1].supported);
}

TEST(Mat4Product, EveryKernelIsGlmsProductBitForBit) {
    for (const skel::Mat4Kernel& k : runnableKernels()) {
        std::mt19937 rng(7);
        for (int trial = 0; trial < 20000; ++trial) {
            const glm::mat4 a = anyMatrix(rng);
            const glm::mat4 b = anyMatrix(rng);
            glm::mat4 out(7.0f);
            k.product(a, b, out);
            ASSERT_TRUE(sameBits(out, a * b)) << k.name << ", trial " << trial;
            // The result may overwrite either operand.
            glm::mat4 a2 = a;
            k.product(a2, b, a2);
            ASSERT_TRUE(sameBits(a2, a * b)) << k.name << ", trial " << trial;
            glm::mat4 b2 = b;
            k.product(a, b2, b2);
            ASSERT_TRUE(sameBits(b2, a * b)) << k.name << ", trial " << trial;
        }
    }
}

TEST(Mat4Product, EveryBoneKernelIsTheParentTimesBoneLocalMatrix) {
    std::uniform_real_distribution<float> u(-2.0f, 2.0f);
    for (const skel::Mat4Kernel& k : runnableKernels()) {
        std::mt19937 rng(11);
        for (int trial = 0; trial < 20000; ++trial) {
            glm::vec3 o(u(rng), u(rng), u(rng));
            switch (trial % 8) {
                case 0:
                    o = glm::vec3(0.0f);
                    break;  // The zero scale.
                case 1:
                    o = glm::vec3(0.0f, 0.0f, o.z);
                    break;  // Along z: the other branch.
                case 2:
                    o = glm::vec3(1e-6f, 0.0f, o.z);
                    break;  // Nearly along z.
                case 3:
                    o = glm::vec3(-0.0f, o.y, -0.0f);
                    break;  // Signed zeros.
                default:
                    break;
            }
            const glm::mat4 local = skel::boneLocalMatrix(o);
            const skel::BoneAxes axes{glm::vec3(local[0]), glm::vec3(local[1])};
            // Only x, y and z of the offset are read; w is the joint transform's 1.
            const glm::vec4 offset(o, trial % 2 ? 1.0f : 123.0f);
            const glm::mat4 a = anyMatrix(rng);
            glm::mat4 out(7.0f);
            k.bone(a, axes, offset, out);
            ASSERT_TRUE(sameBits(out, a * local)) << k.name << ", trial " << trial;
            glm::mat4 a2 = a;
            k.bone(a2, axes, offset, a2);
            ASSERT_TRUE(sameBits(a2, a * local)) << k.name << ", trial " << trial;
        }
    }
}

// A leaf's two products in one call: the same bits as the two alone.
TEST(Mat4Product, EveryLeafKernelIsTheJointAndTheBoneProduct) {
    std::uniform_real_distribution<float> u(-2.0f, 2.0f);
    for (const skel::Mat4Kernel& k : runnableKernels()) {
        std::mt19937 rng(13);
        for (int trial = 0; trial < 20000; ++trial) {
            glm::vec3 o(u(rng), u(rng), u(rng));
            if (trial % 4 == 0) {
                o = glm::vec3(-0.0f, 0.0f, trial % 8 ? o.z : -0.0f);  // Zeros, and along z.
            }
            const glm::mat4 local = skel::boneLocalMatrix(o);
            const skel::BoneAxes axes{glm::vec3(local[0]), glm::vec3(local[1])};
            const glm::mat4 a = anyMatrix(rng);
            glm::mat4 b = anyMatrix(rng);
            b[3] = glm::vec4(o, 1.0f);  // A joint's transform: its offset, then 1.
            glm::mat4 joint(7.0f), bone(7.0f);
            k.leaf(a, b, axes, joint, bone);
            ASSERT_TRUE(sameBits(joint, a * b)) << k.name << ", trial " << trial;
            ASSERT_TRUE(sameBits(bone, a * local)) << k.name << ", trial " << trial;
            // The results may overwrite the operands.
            glm::mat4 a2 = a, b2 = b;
            k.leaf(a2, b2, axes, a2, b2);
            ASSERT_TRUE(sameBits(a2, a * b)) << k.name << ", trial " << trial;
            ASSERT_TRUE(sameBits(b2, a * local)) << k.name << ", trial " << trial;
        }
    }
}

// The functions the model calls pick one of the runnable kernels, so they
// give the same results too.
TEST(Mat4Product, TheDispatchedFunctionsAgree) {
    std::mt19937 rng(3);
    for (int trial = 0; trial < 1000; ++trial) {
        const glm::mat4 a = anyMatrix(rng);
        const glm::mat4 b = anyMatrix(rng);
        glm::mat4 out;
        skel::mat4Product(a, b, out);
        ASSERT_TRUE(sameBits(out, a * b));
        const glm::vec3 o(b[3]);
        const glm::mat4 local = skel::boneLocalMatrix(o);
        skel::boneProduct(a, {glm::vec3(local[0]), glm::vec3(local[1])}, glm::vec4(o, 1.0f), out);
        ASSERT_TRUE(sameBits(out, a * local));
        glm::mat4 leafB = b;
        leafB[3].w = 1.0f;
        glm::mat4 joint, bone;
        skel::leafProduct(a, leafB, {glm::vec3(local[0]), glm::vec3(local[1])}, joint, bone);
        ASSERT_TRUE(sameBits(joint, a * leafB));
        ASSERT_TRUE(sameBits(bone, a * local));
    }
}
