// Storage for `new Joint` / `delete joint`, and for the joints' children
// lists (skeleton/JointList.h).
//
// The assignment makes every joint with `new Joint`, and a 10^6-joint model is
// a million small allocations. From the general heap each costs a malloc, a
// free, 16 bytes of header, and fresh memory backed by 4 KiB pages, which on
// the machines this project is measured on cost ~3.5 ms per MB to touch for
// the first time (about 0.4 s for the joints of such a model). Joint's own
// operator new and delete take their slots from 2 MiB slabs of joints instead,
// backed by transparent huge pages where the kernel allows it: the same `new
// Joint` and `delete joint`, without those costs.
//
// A slab is freed as soon as its last joint is deleted, so loading a large
// model and then a small one gives the memory back; only one emptied slab is
// kept as a spare, so that making and deleting a few joints over and over
// (loading small models in a loop) does not map and fault a fresh 2 MiB page
// each time. Thread-safe: joints may be made and deleted on any thread.
//
// A children list is a vector of Joint*, nearly always of one to a few
// pointers: about 700,000 of them in a 10^6-joint model of human figures. From
// the general heap each is a malloc of a 32-byte chunk for 8 bytes, and a free
// at teardown; the benchmark's load spent about 20 ms making them and most of
// 16 ms deleting the model on them. Lists of up to largestSlabList() pointers
// take a slot from slabs of their size class (8, 16, ... 256 bytes), made and
// given back the same way as the joints' slabs; longer lists use the heap.
// Each of the seven pools keeps its own spare, so once every joint and list
// is gone at most seven emptied slabs (14 MiB) stay mapped.
//
// Under AddressSanitizer the slabs are bypassed (plain ::operator new), so the
// sanitizers still see every joint and list: overflows, use after free, leaks.
#pragma once

#include <cstddef>

#include "skeleton/JointList.h"

namespace skel::detail {

void* allocateJoint();
void deallocateJoint(void* joint) noexcept;

// Holds every pool's lock while it lives, so that the joints and lists this
// thread makes and deletes meanwhile take no lock each: a load builds, and a
// model deletes, up to millions of them at once. Another thread that makes
// or deletes one meanwhile waits for the scope to end, so the scope must not
// wait on such a thread. Scopes nest.
class JointAllocationScope {
  public:
    JointAllocationScope();
    ~JointAllocationScope();
    JointAllocationScope(const JointAllocationScope&) = delete;
    JointAllocationScope& operator=(const JointAllocationScope&) = delete;
};

// For tests: slabs currently held (the spare included), slots currently
// live in them, and whether an empty spare slab is held (0 or 1).
struct SlabStats {
    std::size_t slabs = 0;
    std::size_t live = 0;
    std::size_t spareSlabs = 0;
};
SlabStats jointAllocatorStats();

// Joints one slab holds.
std::size_t jointsPerSlab();

// False when the slabs are bypassed (sanitizer builds).
bool jointSlabsEnabled();

// The same for the children lists whose capacity is `pointers`, and the
// longest list that is kept in slabs (0 when they are bypassed).
SlabStats jointListStats(std::size_t pointers);
std::size_t jointListsPerSlab(std::size_t pointers);
std::size_t largestSlabList();

}  // namespace skel::detail
