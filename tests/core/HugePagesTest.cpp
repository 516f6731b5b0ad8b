// The huge-page helpers: capacities rounded so that a large array's mapping
// is whole 2 MiB pages, small ones left alone, and contents kept. (Whether
// the kernel then backs them with huge pages is a matter of speed, which
// bench/bench_load.cpp measures.)
#include "HugePages.h"

#include "skeleton/HugePageHeap.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <numeric>
#include <random>
#include <string>
#include <vector>

using skel::detail::hugePageCapacity;
using skel::detail::kHugePageBytes;
using skel::detail::kLargeArrayBytes;
using skel::detail::reserveLarge;

TEST(HugePages, SmallArraysKeepTheirSize) {
    for (const std::size_t bytes :
         {std::size_t{0}, std::size_t{1}, std::size_t{4096}, kLargeArrayBytes - 1}) {
        EXPECT_EQ(hugePageCapacity(bytes), bytes);
    }
}

TEST(HugePages, LargeArraysFillWholeHugePagesWithTheirChunkHeader) {
    std::mt19937_64 rng(5);
    for (int i = 0; i < 10'000; ++i) {
        const std::size_t bytes = kLargeArrayBytes + rng() % (std::size_t{1} << 30);
        const std::size_t capacity = hugePageCapacity(bytes);
        EXPECT_GE(capacity, bytes);
        EXPECT_LT(capacity - bytes, kHugePageBytes) << "never more than one page of slack";
        // 32 bytes short of whole pages: glibc's mapping of such a request
        // (the request and its chunk header, rounded to 4 KiB) is exactly
        // those pages.
        EXPECT_EQ((capacity + 32) % kHugePageBytes, 0u) << bytes;
    }
    EXPECT_EQ(hugePageCapacity(kLargeArrayBytes), kHugePageBytes - 32);
}

TEST(HugePages, ReserveLargeKeepsTheElementsAndRoundsTheCapacity) {
    std::vector<int> v(1000);
    std::iota(v.begin(), v.end(), 7);
    const std::vector<int> before = v;
    const std::size_t n = 3'000'000;
    reserveLarge(v, n);
    EXPECT_EQ(v, before);
    EXPECT_GE(v.capacity(), n);
    EXPECT_EQ(v.capacity(), hugePageCapacity(n * sizeof(int)) / sizeof(int));
    reserveLarge(v, 10);  // Already there: nothing changes.
    EXPECT_EQ(v.capacity(), hugePageCapacity(n * sizeof(int)) / sizeof(int));

    std::string s = "the text so far";
    reserveLarge(s, n);
    EXPECT_EQ(s, "the text so far");
    EXPECT_GE(s.capacity(), n);
    EXPECT_EQ(s.capacity() + 1, hugePageCapacity(n + 1));  // With the terminator.
}

namespace {

// The VmFlags of the mapping that holds `address`, from /proc/self/smaps.
// (Unused under ASan, where there is no policy to look at.)
[[maybe_unused]] std::string vmFlagsAt(const void* address) {
    const auto a = reinterpret_cast<std::uintptr_t>(address);
    std::ifstream smaps("/proc/self/smaps");
    std::string line;
    bool inside = false;
    while (std::getline(smaps, line)) {
        unsigned long begin = 0, end = 0;
        // A mapping's first line is "begin-end perms ..."; no field line
        // starts with hex digits and a dash.
        if (std::sscanf(line.c_str(), "%lx-%lx", &begin, &end) == 2) {
            inside = begin <= a && a < end;
        } else if (inside && line.rfind("VmFlags:", 0) == 0) {
            return line;
        }
    }
    return "";
}

}  // namespace

TEST(HugePageHeap, LargeBlocksThenComeFromAnAdvisedHeap) {
#if defined(__SANITIZE_ADDRESS__)
    // The sanitizer's malloc ignores mallopt; the call must say so.
    EXPECT_FALSE(skel::useHugePageHeap());
#else
    if (!std::ifstream("/sys/kernel/mm/transparent_hugepage/enabled")) {
        // A kernel built without transparent huge pages refuses the advice.
        EXPECT_FALSE(skel::useHugePageHeap());
        return;
    }
    ASSERT_TRUE(skel::useHugePageHeap(std::size_t{64} << 20));
    // 8 MiB is far over glibc's usual 128 KiB mmap threshold, so without the
    // policy it would be a mapping of its own, without the advice.
    void* block = std::malloc(std::size_t{8} << 20);
    ASSERT_NE(block, nullptr);
    const std::string flags = vmFlagsAt(static_cast<char*>(block) + (std::size_t{4} << 20));
    std::free(block);
    EXPECT_NE(flags.find(" hg"), std::string::npos) << flags;  // VM_HUGEPAGE.
    // Out-of-range reserves are refused.
    EXPECT_FALSE(skel::useHugePageHeap(0));
    EXPECT_FALSE(skel::useHugePageHeap(std::size_t{1} << 40));
#endif
}
