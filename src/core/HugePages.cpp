#include "HugePages.h"

#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace skel::detail {

void adviseHugePages(void* data, std::size_t bytes, bool aligned) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    constexpr std::uintptr_t kHuge = std::uintptr_t{1} << 21;
    if (!data || bytes < (aligned ? kHuge : 2 * kHuge)) {
        return;
    }
    const auto begin = reinterpret_cast<std::uintptr_t>(data);
    const std::uintptr_t first = (begin + kHuge - 1) & ~(kHuge - 1);
    const std::uintptr_t last = (begin + bytes) & ~(kHuge - 1);
    if (last > first) {
        // Advice only: a kernel without THP refuses it and nothing changes.
        (void)::madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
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
    fresh.reserve(n);
    adviseHugePages(fresh.data(), n);
    fresh.append(s);
    s.swap(fresh);
}

}  // namespace skel::detail
