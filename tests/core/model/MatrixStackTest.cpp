#include "skeleton/model/MatrixStack.h"

#include <cstdlib>
#include <functional>
#include <glm/gtc/matrix_transform.hpp>
#include <new>
#include <vector>

#include "TestUtil.h"

using skeltest::near;

// Every allocation of this program is counted, so that a test can tell that
// the stack's copies share one arena and its pushes write into it in place:
// such a traversal allocates nothing once the arena has its room.
namespace {
std::size_t allocations = 0;
}  // namespace

[[gnu::noinline]] void* operator new(std::size_t size) {
    ++allocations;
    if (void* p = std::malloc(size ? size : 1)) {
        return p;
    }
    throw std::bad_alloc();
}
[[gnu::noinline]] void operator delete(void* p) noexcept {
    std::free(p);
}
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept {
    std::free(p);
}

namespace {

// How many allocations `f()` makes.
template <class F>
std::size_t allocationsOf(F&& f) {
    const std::size_t before = allocations;
    f();
    return allocations - before;
}

glm::mat4 translate(float x, float y, float z) {
    return glm::translate(glm::mat4(1.0f), glm::vec3(x, y, z));
}
glm::mat4 rotateZ(float degrees) {
    return glm::rotate(glm::mat4(1.0f), glm::radians(degrees), glm::vec3(0, 0, 1));
}

}  // namespace

TEST(MatrixStack, EmptyTopIsIdentity) {
    MatrixStack s;
    EXPECT_EQ(s.top(), glm::mat4(1.0f));
    EXPECT_EQ(s.size(), 0u);
}

TEST(MatrixStack, PushMultipliesOnTheRight) {
    MatrixStack s;
    const glm::mat4 a = translate(1, 2, 3);
    const glm::mat4 b = rotateZ(90);
    s.push(a);
    EXPECT_EQ(s.top(), a);
    s.push(b);
    EXPECT_EQ(s.top(), a * b);
    EXPECT_EQ(s.size(), 2u);
    // The child frame's origin sits at the parent's translation.
    EXPECT_TRUE(near(glm::vec3(s.top() * glm::vec4(1, 0, 0, 1)), glm::vec3(1, 3, 3), 1e-6f));
}

TEST(MatrixStack, PopRestoresThePreviousTop) {
    MatrixStack s;
    s.push(translate(1, 0, 0));
    s.push(translate(0, 1, 0));
    EXPECT_TRUE(s.pop());
    EXPECT_EQ(s.top(), translate(1, 0, 0));
    EXPECT_TRUE(s.pop());
    EXPECT_EQ(s.top(), glm::mat4(1.0f));
}

TEST(MatrixStack, PopOnEmptyIsANoOp) {
    MatrixStack s;
    EXPECT_FALSE(s.pop());
    EXPECT_EQ(s.top(), glm::mat4(1.0f));
    s.push(translate(1, 0, 0));
    EXPECT_TRUE(s.pop());
    EXPECT_FALSE(s.pop());
    EXPECT_FALSE(s.pop());
    EXPECT_EQ(s.size(), 0u);
    // Still usable after over-popping.
    s.push(translate(0, 0, 2));
    EXPECT_EQ(s.top(), translate(0, 0, 2));
}

TEST(MatrixStack, ClearEmptiesTheStack) {
    MatrixStack s;
    s.push(translate(1, 0, 0));
    s.push(rotateZ(30));
    s.clear();
    EXPECT_EQ(s.size(), 0u);
    EXPECT_EQ(s.top(), glm::mat4(1.0f));
    // It keeps the room of the two matrices it held.
    EXPECT_EQ(allocationsOf([&] {
                  s.push(translate(0, 0, 1));
                  s.push(translate(0, 0, 1));
              }),
              0u);
    EXPECT_EQ(s.top(), translate(0, 0, 2));
}

TEST(MatrixStack, CopiesAreIndependentValues) {
    MatrixStack a;
    a.push(translate(1, 0, 0));
    MatrixStack b = a;
    b.push(translate(0, 1, 0));
    a.push(translate(0, 0, 1));  // Both push onto the same shared base.
    EXPECT_EQ(a.top(), translate(1, 0, 1));
    EXPECT_EQ(b.top(), translate(1, 1, 0));
    b.pop();
    b.pop();
    EXPECT_EQ(b.top(), glm::mat4(1.0f));
    EXPECT_EQ(a.top(), translate(1, 0, 1));
    a.pop();
    EXPECT_EQ(a.top(), translate(1, 0, 0));
}

TEST(MatrixStack, CopyOutlivesOriginal) {
    MatrixStack* a = new MatrixStack;
    a->push(translate(2, 0, 0));
    MatrixStack b = *a;
    delete a;
    EXPECT_EQ(b.top(), translate(2, 0, 0));
    b.push(rotateZ(10));
    EXPECT_EQ(b.size(), 2u);
}

TEST(MatrixStack, AssignmentAndMove) {
    MatrixStack a;
    a.push(translate(1, 0, 0));
    MatrixStack b;
    b.push(translate(5, 0, 0));
    b = a;
    EXPECT_EQ(b.top(), a.top());
    MatrixStack c = std::move(b);
    EXPECT_EQ(c.top(), translate(1, 0, 0));
    b = c;  // A moved-from stack can be assigned again.
    EXPECT_EQ(b.top(), translate(1, 0, 0));
    c = c;
    EXPECT_EQ(c.top(), translate(1, 0, 0));
}

// The property the recursive traversal relies on: passing a stack by value is
// O(1), and the arena holds only what live stacks can still reach. Room for
// 11 matrices is enough for a binary tree 11 deep, 2047 pushes in all, and
// none of them copies the arena.
TEST(MatrixStack, ByValueRecursionKeepsTheArenaAsSmallAsTheDepth) {
    std::size_t pushes = 0;
    const std::function<void(MatrixStack, int)> walk = [&](MatrixStack s, int depth) {
        s.push(translate(0, 1, 0));
        ++pushes;
        ASSERT_EQ(s.top(), translate(0, static_cast<float>(s.size()), 0));
        if (depth > 0) {
            walk(s, depth - 1);
            walk(s, depth - 1);
        }
    };
    MatrixStack root;
    root.reserve(11);
    EXPECT_EQ(allocationsOf([&] { walk(root, 10); }), 0u);
    EXPECT_EQ(pushes, 2047u);
    // One more level needs one more slot.
    EXPECT_GT(allocationsOf([&] { walk(root, 11); }), 0u);
}

TEST(MatrixStack, MatchesAVectorStackOnRandomOperations) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    std::vector<MatrixStack> stacks(4);
    std::vector<std::vector<glm::mat4>> model(4, std::vector<glm::mat4>{glm::mat4(1.0f)});
    for (int step = 0; step < 5000; ++step) {
        const int i = static_cast<int>(rng() % 4);
        switch (rng() % 5) {
            case 0:
            case 1: {
                const glm::mat4 m = translate(u(rng), u(rng), u(rng)) * rotateZ(u(rng) * 180.0f);
                stacks[i].push(m);
                model[i].push_back(model[i].back() * m);
                break;
            }
            case 2:
                EXPECT_EQ(stacks[i].pop(), model[i].size() > 1);
                if (model[i].size() > 1) {
                    model[i].pop_back();
                }
                break;
            case 3: {
                const int j = static_cast<int>(rng() % 4);
                stacks[j] = stacks[i];
                model[j] = model[i];
                break;
            }
            case 4:
                if (rng() % 20 == 0) {
                    stacks[i].clear();
                    model[i].resize(1);
                }
                break;
        }
        for (int k = 0; k < 4; ++k) {
            ASSERT_EQ(stacks[k].size(), model[k].size() - 1);
            ASSERT_EQ(stacks[k].top(), model[k].back());
        }
    }
}

// The two ways a copy can still need the slot another stack is about to
// write: a deeper copy of the same stack, and a copy left behind by a pop.
TEST(MatrixStack, PushingBesideADeeperCopyLeavesTheCopyAlone) {
    MatrixStack a;
    a.push(translate(1, 0, 0));
    MatrixStack deeper = a;
    deeper.push(translate(0, 1, 0));
    a.push(translate(0, 0, 1));  // Would overwrite deeper's top if shared.
    EXPECT_EQ(deeper.top(), translate(1, 1, 0));
    EXPECT_EQ(a.top(), translate(1, 0, 1));

    MatrixStack b;
    b.push(translate(2, 0, 0));
    b.push(translate(0, 2, 0));
    MatrixStack kept = b;
    b.pop();
    b.pop();
    b.push(translate(0, 0, 2));  // Slot 1 is still kept's.
    EXPECT_EQ(kept.top(), translate(2, 2, 0));
    EXPECT_TRUE(kept.pop());
    EXPECT_EQ(kept.top(), translate(2, 0, 0));
    EXPECT_EQ(b.top(), translate(0, 0, 2));
}

// clear() on the only stack of an arena keeps the arena for reuse; on a
// shared one it leaves the arena to the other copies. Either way it is empty
// afterwards and the copies are untouched.
TEST(MatrixStack, ClearAloneOrShared) {
    MatrixStack alone;
    for (int i = 0; i < 100; ++i) {
        alone.push(translate(1, 0, 0));
    }
    alone.clear();
    EXPECT_EQ(alone.size(), 0u);
    EXPECT_EQ(alone.top(), glm::mat4(1.0f));
    EXPECT_EQ(allocationsOf([&] {
                  for (int i = 0; i < 100; ++i) {
                      alone.push(translate(1, 0, 0));
                  }
              }),
              0u)
        << "the arena and its room stay";
    alone.clear();
    alone.push(translate(0, 2, 0));
    EXPECT_EQ(alone.top(), translate(0, 2, 0));

    MatrixStack shared = alone;
    shared.push(translate(0, 0, 3));
    alone.clear();
    EXPECT_EQ(alone.top(), glm::mat4(1.0f));
    EXPECT_EQ(shared.top(), translate(0, 2, 3));
    alone.push(translate(5, 0, 0));  // A fresh arena: shared is not disturbed.
    EXPECT_EQ(shared.top(), translate(0, 2, 3));
    EXPECT_TRUE(shared.pop());
    EXPECT_EQ(shared.top(), translate(0, 2, 0));
    EXPECT_EQ(alone.top(), translate(5, 0, 0));
}

// reserve() makes the arena that copies share, so a traversal's pushes land
// in room set aside once; the stack itself stays empty.
TEST(MatrixStack, ReserveKeepsTheStackEmptyAndSharesTheRoom) {
    MatrixStack kept;
    kept.reserve(64);
    EXPECT_EQ(kept.size(), 0u);
    EXPECT_EQ(kept.top(), glm::mat4(1.0f));
    std::function<void(MatrixStack, int)> walk = [&](MatrixStack s, int depth) {
        s.push(translate(0, 1, 0));
        EXPECT_EQ(s.top(), translate(0, static_cast<float>(65 - depth), 0));
        if (depth > 1) {
            walk(s, depth - 1);
        }
    };
    EXPECT_EQ(allocationsOf([&] {
                  walk(kept, 64);
                  walk(kept, 64);  // Again, in the same arena.
              }),
              0u);
    EXPECT_EQ(kept.size(), 0u);
    // The copies are gone, and with them their claim on the arena: kept
    // pushes in place, as the only stack left.
    EXPECT_EQ(allocationsOf([&] { kept.push(translate(1, 0, 0)); }), 0u);
    EXPECT_EQ(kept.top(), translate(1, 0, 0));
}
