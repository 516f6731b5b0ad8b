// Joint's operator new/delete and its children lists' allocator
// (src/core/JointAllocator.h): every joint and list gets its own storage,
// slabs are given back when their last slot goes, and it holds up under
// threads. In sanitizer builds the slabs are bypassed; the tests then check
// that, and that joints and lists still work.
#include "JointAllocator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <random>
#include <thread>
#include <vector>

#include "skeleton/Joint.h"

using skel::detail::jointAllocatorStats;
using skel::detail::jointListsPerSlab;
using skel::detail::jointListStats;
using skel::detail::jointSlabsEnabled;
using skel::detail::jointsPerSlab;
using skel::detail::largestSlabList;

namespace {

// Every joint's storage is its own: each one keeps what was written to it.
void fillAndCheck(const std::vector<Joint*>& joints) {
    for (std::size_t i = 0; i < joints.size(); ++i) {
        joints[i]->index = static_cast<int>(i);
        joints[i]->transform[3][0] = static_cast<float>(i);
    }
    for (std::size_t i = 0; i < joints.size(); ++i) {
        ASSERT_EQ(joints[i]->index, static_cast<int>(i));
        ASSERT_EQ(joints[i]->transform[3][0], static_cast<float>(i));
        ASSERT_EQ(reinterpret_cast<std::uintptr_t>(joints[i]) % alignof(Joint), 0u);
    }
}

}  // namespace

TEST(JointAllocator, NewJointIsAFreshDefaultJoint) {
    Joint* j = new Joint;
    EXPECT_EQ(j->transform, glm::mat4(1.0f));
    EXPECT_TRUE(j->children.empty());
    EXPECT_EQ(j->index, -1);
    j->children.push_back(j);
    delete j;
    delete static_cast<Joint*>(nullptr);  // Allowed, does nothing.
}

TEST(JointAllocator, SlabsComeAndGoWithTheirJoints) {
    const auto before = jointAllocatorStats();
    const std::size_t n = jointsPerSlab() * 2 + 7;  // Three slabs' worth.
    std::vector<Joint*> joints;
    for (std::size_t i = 0; i < n; ++i) {
        joints.push_back(new Joint);
    }
    fillAndCheck(joints);
    std::vector<Joint*> sorted = joints;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end());

    const auto during = jointAllocatorStats();
    if (jointSlabsEnabled()) {
        EXPECT_EQ(during.live, before.live + n);
        // Three slabs more than the joints already alive need (a spare
        // held before is one of them), a fourth if theirs was nearly full.
        const std::size_t held = before.slabs - before.spareSlabs;
        EXPECT_GE(during.slabs, held + 3);
        EXPECT_LE(during.slabs, held + 4);
        EXPECT_EQ(during.spareSlabs, 0u);
    } else {
        EXPECT_EQ(during.slabs, 0u);
        EXPECT_EQ(during.live, 0u);
    }
    for (Joint* j : joints) {
        delete j;
    }
    const auto after = jointAllocatorStats();
    EXPECT_EQ(after.live, before.live);
    // Emptied slabs are given back, all but one spare.
    EXPECT_LE(after.slabs - after.spareSlabs, before.slabs - before.spareSlabs);
    EXPECT_LE(after.spareSlabs, 1u);
    if (jointSlabsEnabled()) {
        EXPECT_EQ(after.spareSlabs, 1u);
    }
}

TEST(JointAllocator, ALoneJointMadeAndDeletedOverAndOverKeepsOneSlab) {
    const auto before = jointAllocatorStats();
    Joint* first = new Joint;
    delete first;
    for (int i = 0; i < 1000; ++i) {
        Joint* j = new Joint;
        j->index = i;
        if (jointSlabsEnabled()) {
            ASSERT_EQ(j, first) << "the spare slab's first slot, every time";
            ASSERT_LE(jointAllocatorStats().slabs, std::max<std::size_t>(before.slabs, 1));
        }
        delete j;
    }
    EXPECT_EQ(jointAllocatorStats().live, before.live);
}

TEST(JointAllocator, FreedSlotsAreReusedInAnyOrder) {
    std::mt19937 rng(3);
    std::vector<Joint*> joints;
    const auto before = jointAllocatorStats();
    for (int round = 0; round < 20; ++round) {
        const std::size_t grow = rng() % 5000;
        for (std::size_t i = 0; i < grow; ++i) {
            joints.push_back(new Joint);
        }
        std::shuffle(joints.begin(), joints.end(), rng);
        const std::size_t drop = joints.empty() ? 0 : rng() % joints.size();
        for (std::size_t i = 0; i < drop; ++i) {
            delete joints.back();
            joints.pop_back();
        }
        fillAndCheck(joints);
        if (jointSlabsEnabled()) {
            // The allocator counts exactly the joints alive.
            const std::size_t live = jointAllocatorStats().live - before.live;
            EXPECT_EQ(live, joints.size());
        }
    }
    for (Joint* j : joints) {
        delete j;
    }
    EXPECT_EQ(jointAllocatorStats().live, before.live);
}

TEST(JointAllocator, ThreadsMakeAndDeleteJointsTogether) {
    const auto before = jointAllocatorStats();
    constexpr int kThreads = 4;
    std::vector<std::vector<Joint*>> handOver(kThreads);
    std::vector<std::thread> threads;
    for (int t = 0; t < kThreads; ++t) {
        threads.emplace_back([t, &handOver] {
            std::mt19937 rng(static_cast<unsigned>(t));
            std::vector<Joint*> mine;
            for (int step = 0; step < 40000; ++step) {
                if (mine.empty() || rng() % 3 != 0) {
                    mine.push_back(new Joint);
                    mine.back()->index = t;
                    // Lists of every slab class, and a few from the heap.
                    const std::size_t kids = rng() % 40;
                    for (std::size_t c = 0; c < kids; ++c) {
                        mine.back()->children.push_back(mine.back());
                    }
                } else {
                    const std::size_t k = rng() % mine.size();
                    EXPECT_EQ(mine[k]->index, t);
                    for (const Joint* c : mine[k]->children) {
                        EXPECT_EQ(c, mine[k]);
                    }
                    delete mine[k];
                    mine[k] = mine.back();
                    mine.pop_back();
                }
            }
            handOver[t] = std::move(mine);  // Deleted by another thread below.
        });
    }
    for (std::thread& th : threads) {
        th.join();
    }
    threads.clear();
    for (int t = 0; t < kThreads; ++t) {
        threads.emplace_back([t, &handOver] {
            for (Joint* j : handOver[(t + 1) % kThreads]) {
                EXPECT_EQ(j->index, (t + 1) % kThreads);
                for (const Joint* c : j->children) {
                    EXPECT_EQ(c, j);
                }
                delete j;
            }
        });
    }
    for (std::thread& th : threads) {
        th.join();
    }
    const auto after = jointAllocatorStats();
    EXPECT_EQ(after.live, before.live);
    EXPECT_LE(after.slabs - after.spareSlabs, before.slabs - before.spareSlabs);
    EXPECT_LE(after.spareSlabs, 1u);
}

// Lists alive in the slabs of the size class that a list of `capacity`
// pointers takes its slot from.
namespace {
std::size_t listsLive(std::size_t capacity) {
    return jointListStats(capacity).live;
}
}  // namespace

TEST(JointListAllocator, ListsOfEveryLengthKeepTheirContents) {
    std::vector<Joint*> joints;
    for (int i = 0; i < 1000; ++i) {
        joints.push_back(new Joint);
    }
    {
        JointList list;
        for (std::size_t i = 0; i < joints.size(); ++i) {
            list.push_back(joints[i]);
            // Growing moved everything across size classes, into the heap
            // at last: it all survived each move.
            ASSERT_EQ(list.size(), i + 1);
            for (std::size_t k = 0; k <= i; k += 1 + k / 8) {
                ASSERT_EQ(list[k], joints[k]);
            }
            ASSERT_EQ(list.back(), joints[i]);
        }
        // A JointList is a vector of Joint*: it converts by its iterators.
        EXPECT_EQ(std::vector<Joint*>(list.begin(), list.end()), joints);
        EXPECT_EQ(JointList(joints.begin(), joints.end()), list);
    }
    for (Joint* j : joints) {
        delete j;
    }
}

TEST(JointListAllocator, ShortListsComeFromSlabsAndLongOnesFromTheHeap) {
    if (!jointSlabsEnabled()) {
        EXPECT_EQ(largestSlabList(), 0u);
        EXPECT_EQ(jointListsPerSlab(1), 0u);
        EXPECT_EQ(jointListStats(1).live, 0u);
        return;
    }
    ASSERT_GE(largestSlabList(), 4u);
    for (std::size_t capacity = 1; capacity <= largestSlabList() + 3; ++capacity) {
        const std::size_t before = listsLive(capacity);
        JointList list;
        list.reserve(capacity);
        ASSERT_EQ(list.capacity(), capacity);
        if (capacity <= largestSlabList()) {
            EXPECT_EQ(listsLive(capacity), before + 1) << capacity;
            // A slot is at most twice the list: half a slab, at least, is
            // the lists' own bytes.
            EXPECT_GE(jointListsPerSlab(capacity) * capacity * sizeof(Joint*),
                      std::size_t{1} << 20);
        } else {
            EXPECT_EQ(jointListsPerSlab(capacity), 0u);
        }
        list.clear();
        list.shrink_to_fit();
        EXPECT_EQ(listsLive(capacity), before);
    }
}

TEST(JointListAllocator, SlabsComeAndGoWithTheirLists) {
    if (!jointSlabsEnabled()) {
        // Sanitizer builds: every list is the heap's, and no slab is held.
        std::vector<JointList> lists(100, JointList{nullptr});
        EXPECT_EQ(jointListStats(1).slabs, 0u);
        EXPECT_EQ(jointListStats(1).live, 0u);
        return;
    }
    const auto before = jointListStats(1);
    const std::size_t n = jointListsPerSlab(1) * 2 + 5;
    std::vector<JointList> lists(n);
    for (JointList& l : lists) {
        l.push_back(nullptr);
    }
    const auto during = jointListStats(1);
    EXPECT_EQ(during.live, before.live + n);
    EXPECT_GE(during.slabs, before.slabs - before.spareSlabs + 3);
    lists.clear();
    const auto after = jointListStats(1);
    EXPECT_EQ(after.live, before.live);
    EXPECT_EQ(after.spareSlabs, 1u);
    EXPECT_LE(after.slabs - after.spareSlabs, before.slabs - before.spareSlabs);
}

TEST(JointAllocationScope, AnotherThreadsJointWaitsForTheScopeToEnd) {
    std::atomic<bool> made{false};
    std::thread other;
    {
        const skel::detail::JointAllocationScope pools;
        const skel::detail::JointAllocationScope nested;  // Scopes nest.
        // This thread makes and deletes joints and lists as it likes.
        std::vector<Joint*> joints;
        for (int i = 0; i < 1000; ++i) {
            joints.push_back(new Joint);
            joints.back()->children.push_back(joints.front());
        }
        fillAndCheck(joints);
        for (Joint* j : joints) {
            delete j;
        }
        other = std::thread([&made] {
            delete new Joint;
            made = true;
        });
        // Long enough for the other thread to have made its joint, had
        // nothing held it back.
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        if (jointSlabsEnabled()) {
            EXPECT_FALSE(made) << "a joint was made while the pools were held";
        }
    }
    other.join();
    EXPECT_TRUE(made);
    // The locks are free again, on this thread and the others.
    std::thread([] { delete new Joint; }).join();
    delete new Joint;
}
