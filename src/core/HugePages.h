// Large arrays in the core (matrix lists, the joint table, parse records, the
// file text) are backed by 2 MiB pages where the kernel allows it.
//
// Why: the first write to fresh memory costs a page fault per 4 KiB page. On
// the machines this project is measured on, a fault costs microseconds, so
// filling the two matrix lists of a 10^6-joint model (128 MB) cost about
// 320 ms, most of its load time; with transparent huge pages the same fill
// takes under 20 ms. Linux only honours the advice when
// /sys/kernel/mm/transparent_hugepage/enabled is "always" or "madvise";
// elsewhere it is a no-op and nothing else changes.
//
// Only whole, aligned 2 MiB pages inside a mapping can be huge, and on
// these machines a 4 KiB fault costs ~12 us, so the two partial pages at the
// ends of a 4 MB array cost as much as the rest of it. A large malloc is its
// own mapping, which Linux places on a 2 MiB boundary when its length is a
// whole number of 2 MiB pages; so reserveLarge rounds a large capacity up
// until glibc's mapping (the array plus its 16-byte chunk header, rounded to
// 4 KiB) is exactly that. Its last page is then whole; its first holds the
// chunk header, which malloc has already written, so that page is collapsed
// into a huge one at once (MADV_COLLAPSE, Linux 6.1+) instead of faulting
// in 512 pieces. With another allocator, or an array from the heap, the
// rounding only costs the slack (under 2 MiB) and the pages inside still get
// the advice.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace skel::detail {

inline constexpr std::size_t kHugePageBytes = std::size_t{1} << 21;

// Arrays at least this large are rounded to whole huge pages.
inline constexpr std::size_t kLargeArrayBytes = std::size_t{1} << 20;

// Advises the kernel to use huge pages for the whole 2 MiB pages of
// [data, data + bytes), counting the one it starts in when it starts just
// past a boundary (after a malloc chunk header), and the one it ends in when
// it ends less than 4 KiB before a boundary (the rest of its mapping). Does
// nothing for ranges smaller than kLargeArrayBytes unless `aligned` says the
// range is exactly whole huge pages (a joint slab).
void adviseHugePages(void* data, std::size_t bytes, bool aligned = false);

// How many bytes to ask malloc for, at least `bytes`, so that its mapping is
// whole huge pages (see above); `bytes` itself when it is small.
std::size_t hugePageCapacity(std::size_t bytes);

// v.reserve(n), with fresh storage advised for huge pages before anything
// is written to it (and, when large, a capacity rounded to whole huge
// pages). Keeps v's elements; no-op when v already holds n.
template <class T>
void reserveLarge(std::vector<T>& v, std::size_t n) {
    if (v.capacity() >= n) {
        return;
    }
    std::vector<T> fresh;
    fresh.reserve(hugePageCapacity(n * sizeof(T)) / sizeof(T));
    adviseHugePages(fresh.data(), fresh.capacity() * sizeof(T));
    fresh.insert(fresh.end(), std::make_move_iterator(v.begin()), std::make_move_iterator(v.end()));
    v.swap(fresh);
}

// The same for a string that is about to hold n characters.
void reserveLarge(std::string& s, std::size_t n);

}  // namespace skel::detail
