// A process-wide memory policy for short-lived programs: malloc's heap on
// transparent huge pages.
//
// Why: on the machines this project is measured on, the first write to a
// fresh 4 KiB page costs about 12 us. `skeleton-cli render` of a 13-joint
// figure touches about 40 MB it has never touched before (Mesa zeroes its
// 15 MB of 4x MSAA buffers when it allocates them; compiling the shaders
// mallocs thousands of small blocks): 12,400 page faults, against 4,000
// with this policy, which took the run from 240 to 164 ms. Mesa's buffers
// are ordinary mallocs, so the program can only speed them up by choosing
// where malloc puts them.
//
// Library code never calls this: it changes how the whole process
// allocates. A program calls it once, first thing in main(), before it
// starts any threads.
#pragma once

#include <cstddef>

namespace skel {

// Grows glibc's heap by `reserveBytes` (address space only: nothing is
// touched) and advises the kernel to back that stretch with 2 MiB pages;
// blocks of up to 32 MiB (glibc's largest setting) then come from the heap
// rather than from mappings of their own, and freed memory stays in the
// process for reuse instead of going back to the kernel. Returns false when
// malloc is not glibc's (a sanitizer's, say; nothing changes), when the heap
// cannot grow in place or the kernel has no transparent huge pages (the
// thresholds stay set; only speed differs). Where transparent huge pages are
// switched off at run time the advice is recorded and has no effect.
bool useHugePageHeap(std::size_t reserveBytes = std::size_t{64} << 20);

}  // namespace skel
