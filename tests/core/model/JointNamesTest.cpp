// JointNames: the one lookup by name, checked against a linear scan.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "skeleton/formats/Diagnostic.h"
#include "skeleton/model/JointNames.h"

namespace {

skel::NameMatch scan(const std::vector<std::string>& names, std::string_view name) {
    skel::NameMatch m;
    for (std::size_t i = 0; i < names.size(); ++i) {
        if (names[i] != name) {
            continue;
        }
        (m.first < 0 ? m.first : m.second) = static_cast<int>(i);
        if (m.second >= 0) {
            break;
        }
    }
    return m;
}

TEST(JointNames, FindsTheLowestIndexAndTheNextOneWhenANameRepeats) {
    const std::vector<std::string_view> names{"Hips", "Spine", "Hips", "Head", "Hips"};
    const skel::JointNames index(names);
    EXPECT_EQ(index.find("Spine").first, 1);
    EXPECT_TRUE(index.find("Spine").unique());
    EXPECT_EQ(index.find("Hips").first, 0);
    EXPECT_EQ(index.find("Hips").second, 2);
    EXPECT_FALSE(index.find("Hips").unique());
    EXPECT_FALSE(index.find("Hip").found());
    EXPECT_FALSE(index.find("").found());
    EXPECT_FALSE(skel::JointNames().find("Hips").found());
}

TEST(JointNames, AgreesWithALinearScanOnRandomNames) {
    std::mt19937 rng(7);
    for (int round = 0; round < 200; ++round) {
        std::vector<std::string> names(rng() % 40);
        for (std::string& n : names) {
            n = std::string(1, static_cast<char>('a' + rng() % 6)) + std::to_string(rng() % 3);
        }
        const skel::JointNames index(std::vector<std::string_view>(names.begin(), names.end()));
        for (char c = 'a'; c < 'h'; ++c) {
            for (int k = 0; k < 4; ++k) {
                const std::string probe = std::string(1, c) + std::to_string(k);
                const skel::NameMatch want = scan(names, probe);
                const skel::NameMatch got = index.find(probe);
                EXPECT_EQ(got.first, want.first) << probe;
                EXPECT_EQ(got.second, want.second) << probe;
            }
        }
    }
}

TEST(Counted, UsesTheSingularForOneOnly) {
    EXPECT_EQ(skel::counted(0, "joint"), "0 joints");
    EXPECT_EQ(skel::counted(1, "joint"), "1 joint");
    EXPECT_EQ(skel::counted(3, "joint"), "3 joints");
    EXPECT_EQ(skel::counted(1, "child", "children"), "1 child");
    EXPECT_EQ(skel::counted(2, "child", "children"), "2 children");
}

}  // namespace
