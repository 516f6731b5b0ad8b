#include "HugePages.h"

#include <cstdint>
#include <cstdlib>

#include "skeleton/HugePageHeap.h"

#if defined(__linux__)
#include <sys/mman.h>
#if defined(__GLIBC__)
#include <malloc.h>
#include <unistd.h>
#endif
#if !defined(MADV_COLLAPSE)
#define MADV_COLLAPSE 25  // Linux 6.1; glibc 2.36's headers predate it.
#endif
#endif

namespace skel::detail {

namespace {

// glibc puts a 16-byte header in front of each chunk; a mapped chunk's
// length is the request plus 8 bytes, rounded up to 16 and then to 4 KiB.
constexpr std::size_t kChunkHeader = 16;
constexpr std::size_t kSlack = 32;
constexpr std::size_t kPageBytes = 4096;

}  // namespace

std::size_t hugePageCapacity(std::size_t bytes) {
    if (bytes < kLargeArrayBytes) {
        return bytes;
    }
    const std::size_t pages = (bytes + kSlack + kHugePageBytes - 1) / kHugePageBytes;
    return pages * kHugePageBytes - kSlack;
}

void adviseHugePages(void* data, std::size_t bytes, bool aligned) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if (!data || bytes < (aligned ? kHugePageBytes : kLargeArrayBytes)) {
        return;
    }
    const auto begin = reinterpret_cast<std::uintptr_t>(data);
    std::uintptr_t first = begin & ~(kHugePageBytes - 1);
    const bool headerPage = begin != first && begin - first <= kChunkHeader;
    if (begin != first && !headerPage) {
        first += kHugePageBytes;  // That page holds other memory too.
    }
    const std::uintptr_t last = (begin + bytes + kPageBytes - 1) & ~(kHugePageBytes - 1);
    if (last <= first) {
        return;
    }
    // Advice only: a kernel without THP (or without MADV_COLLAPSE) refuses
    // it and nothing changes.
    (void)::madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
    if (headerPage) {
        (void)::madvise(reinterpret_cast<void*>(first), kHugePageBytes, MADV_COLLAPSE);
    }
#else
    (void)data;
    (void)bytes;
    (void)aligned;
#endif
}

void reserveLarge(std::string& s, std::size_t n) {
    if (s.capacity() >= n) {
        return;
    }
    std::string fresh;
    fresh.reserve(hugePageCapacity(n + 1) - 1);  // The string's own terminator.
    adviseHugePages(fresh.data(), fresh.capacity() + 1);
    fresh.append(s);
    s.swap(fresh);
}

}  // namespace skel::detail

namespace skel {

bool useHugePageHeap(std::size_t reserveBytes) {
#if defined(__linux__) && defined(__GLIBC__) && defined(MADV_HUGEPAGE)
    using detail::kHugePageBytes;
    constexpr int kLargestMmapThreshold = 32 << 20;  // glibc's limit on LP64.
    constexpr int kDefaultTopPad = 128 << 10;        // mallopt(3).
    if (reserveBytes < kHugePageBytes || reserveBytes > (std::size_t{1} << 30)) {
        return false;
    }
    // A sanitizer's malloc accepts mallopt and ignores it (returns 0).
    if (::mallopt(M_MMAP_THRESHOLD, kLargestMmapThreshold) != 1) {
        return false;
    }
    const int reserve = static_cast<int>(reserveBytes);
    ::mallopt(M_TRIM_THRESHOLD, reserve + kLargestMmapThreshold);  // Keep what was freed.
    ::mallopt(M_TOP_PAD, reserve);
    // One block smaller than the threshold makes malloc extend the heap by
    // it plus the pad; once freed, all of it is the heap's free top.
    const auto before = reinterpret_cast<std::uintptr_t>(::sbrk(0));
    void* block = std::malloc(kHugePageBytes);
    const auto after = reinterpret_cast<std::uintptr_t>(::sbrk(0));
    std::free(block);
    ::mallopt(M_TOP_PAD, kDefaultTopPad);
    if (!block || after < before + reserveBytes) {
        return false;  // The heap could not grow in place (malloc fell back to mmap).
    }
    const std::uintptr_t first = (before + kHugePageBytes - 1) & ~(kHugePageBytes - 1);
    const std::uintptr_t last = after & ~(kHugePageBytes - 1);
    return ::madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE) == 0;
#else
    (void)reserveBytes;
    return false;
#endif
}

}  // namespace skel
