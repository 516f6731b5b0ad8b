#include "HugePages.h"

#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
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
