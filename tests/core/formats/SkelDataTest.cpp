// ChildTable: each joint's children, in index order, from a parents array.
#include "skeleton/formats/SkelData.h"

#include <algorithm>
#include <random>

#include "TestUtil.h"

using skel::ChildTable;

namespace {

// The children of `joint` found the plain way: a scan of every joint.
std::vector<int> scanChildren(const std::vector<int>& parents, int joint) {
    std::vector<int> children;
    for (int i = 0; i < static_cast<int>(parents.size()); ++i) {
        if (parents[i] == joint) {
            children.push_back(i);
        }
    }
    return children;
}

std::vector<int> rowOf(const ChildTable& table, int joint) {
    const ChildTable::Row row = table.children(joint);
    return std::vector<int>(row.begin(), row.end());
}

}  // namespace

TEST(ChildTable, ListsEachJointsChildrenInIndexOrder) {
    // A parent may come after its child (as in a .skel file).
    const std::vector<int> parents{3, -1, 3, 1, 1, 3};
    const ChildTable table(parents);
    ASSERT_EQ(table.jointCount(), 6u);
    EXPECT_EQ(rowOf(table, 1), (std::vector<int>{3, 4}));
    EXPECT_EQ(rowOf(table, 3), (std::vector<int>{0, 2, 5}));
    for (const int leaf : {0, 2, 4, 5}) {
        EXPECT_TRUE(table.children(leaf).empty()) << leaf;
        EXPECT_EQ(table.children(leaf).size(), 0u) << leaf;
    }
}

TEST(ChildTable, AParentOutsideTheJointsIsNone) {
    const ChildTable table(std::vector<int>{-1, 0, 7, -5, 0});
    EXPECT_EQ(rowOf(table, 0), (std::vector<int>{1, 4}));
    std::size_t listed = 0;
    for (int j = 0; j < 5; ++j) {
        listed += table.children(j).size();
    }
    EXPECT_EQ(listed, 2u);
    EXPECT_EQ(ChildTable(std::vector<int>{}).jointCount(), 0u);
}

TEST(ChildTable, RandomTreesAgreeWithAScan) {
    std::mt19937 rng(36);
    for (int trial = 0; trial < 200; ++trial) {
        const int n = 1 + static_cast<int>(rng() % 300);
        // Parents anywhere in the array: a random tree with shuffled indices.
        std::vector<int> order(n);
        for (int i = 0; i < n; ++i) {
            order[i] = i;
        }
        std::shuffle(order.begin(), order.end(), rng);
        std::vector<int> parents(n, -1);
        for (int k = 1; k < n; ++k) {
            // Chains when the bit is set, bushes otherwise.
            const int parentRank = (trial & 1) ? k - 1 : static_cast<int>(rng() % k);
            parents[order[k]] = order[parentRank];
        }
        const ChildTable table(parents);
        std::size_t listed = 0;
        for (int j = 0; j < n; ++j) {
            ASSERT_EQ(rowOf(table, j), scanChildren(parents, j)) << "trial " << trial;
            listed += table.children(j).size();
        }
        EXPECT_EQ(listed, static_cast<std::size_t>(n - 1));
    }
}
