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
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace skel::detail {

// Advises the kernel to use huge pages for the whole 2 MiB pages inside
// [data, data + bytes). Does nothing for ranges smaller than 4 MiB unless
// `aligned` says the range is exactly whole huge pages (a joint slab).
void adviseHugePages(void* data, std::size_t bytes, bool aligned = false);

// v.reserve(n), with fresh storage advised for huge pages before anything
// is written to it. Keeps v's elements; no-op when v already holds n.
template <class T>
void reserveLarge(std::vector<T>& v, std::size_t n) {
    if (v.capacity() >= n) {
        return;
    }
    std::vector<T> fresh;
    fresh.reserve(n);
    adviseHugePages(fresh.data(), n * sizeof(T));
    fresh.insert(fresh.end(), std::make_move_iterator(v.begin()), std::make_move_iterator(v.end()));
    v.swap(fresh);
}

// The same for a string that is about to hold n characters.
void reserveLarge(std::string& s, std::size_t n);

}  // namespace skel::detail
