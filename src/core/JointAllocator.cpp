#include "JointAllocator.h"

#include <cstdint>
#include <cstdlib>
#include <mutex>
#include <new>
#include <utility>

#include "HugePages.h"
#include "skeleton/Joint.h"

#if defined(__SANITIZE_ADDRESS__)
#define SKELETON_JOINT_SLABS 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SKELETON_JOINT_SLABS 0
#endif
#endif
#ifndef SKELETON_JOINT_SLABS
#define SKELETON_JOINT_SLABS 1
#endif

namespace skel::detail {

namespace {

constexpr std::size_t kSlabBytes = std::size_t{1} << 21;  // One huge page.

struct FreeSlot {
    FreeSlot* next;
};

// A slab is one aligned 2 MiB block: this header, then the joint slots. A
// slot's slab is found by rounding its address down to kSlabBytes.
struct Slab {
    Slab* prev = nullptr;  // In the list of slabs with a free slot.
    Slab* next = nullptr;
    FreeSlot* freeSlots = nullptr;  // Slots freed since.
    std::size_t unused = 0;         // Slots never handed out, at the end.
    std::size_t live = 0;
    bool listed = false;
};

constexpr std::size_t kSlot = (sizeof(Joint) + alignof(std::max_align_t) - 1) /
                              alignof(std::max_align_t) * alignof(std::max_align_t);
constexpr std::size_t kFirstSlot = (sizeof(Slab) + kSlot - 1) / kSlot * kSlot;
constexpr std::size_t kSlotsPerSlab = (kSlabBytes - kFirstSlot) / kSlot;
static_assert(kSlot >= sizeof(FreeSlot));

char* slotAt(Slab* slab, std::size_t i) {
    return reinterpret_cast<char*>(slab) + kFirstSlot + i * kSlot;
}

Slab* slabOf(void* slot) {
    return reinterpret_cast<Slab*>(reinterpret_cast<std::uintptr_t>(slot) & ~(kSlabBytes - 1));
}

// Slabs with at least one free slot, most recently used first. Full slabs are
// on no list; a slab is found again from any of its slots.
struct Pool {
    std::mutex mutex;
    Slab* open = nullptr;
    Slab* spare = nullptr;  // One emptied slab kept for the next joints.
    std::size_t slabs = 0;  // Including the spare.
    std::size_t live = 0;

    void link(Slab* s) {
        s->prev = nullptr;
        s->next = open;
        if (open) {
            open->prev = s;
        }
        open = s;
        s->listed = true;
    }
    void unlink(Slab* s) {
        (s->prev ? s->prev->next : open) = s->next;
        if (s->next) {
            s->next->prev = s->prev;
        }
        s->listed = false;
    }
};

Pool& pool() {
    static Pool* p = new Pool;  // Never destroyed: joints may outlive statics.
    return *p;
}

constexpr bool kSlabs = SKELETON_JOINT_SLABS != 0;

}  // namespace

void* allocateJoint() {
    if constexpr (!kSlabs) {
        return ::operator new(sizeof(Joint));
    }
    Pool& p = pool();
    std::lock_guard<std::mutex> lock(p.mutex);
    Slab* s = p.open;
    if (!s && p.spare) {
        s = std::exchange(p.spare, nullptr);
        p.link(s);
    }
    if (!s) {
        void* block = std::aligned_alloc(kSlabBytes, kSlabBytes);
        if (!block) {
            throw std::bad_alloc();
        }
        adviseHugePages(block, kSlabBytes, true);
        s = new (block) Slab;
        s->unused = kSlotsPerSlab;
        p.link(s);
        ++p.slabs;
    }
    void* slot;
    if (s->freeSlots) {
        slot = s->freeSlots;
        s->freeSlots = s->freeSlots->next;
    } else {
        slot = slotAt(s, kSlotsPerSlab - s->unused);
        --s->unused;
    }
    ++s->live;
    ++p.live;
    if (!s->freeSlots && s->unused == 0) {
        p.unlink(s);
    }
    return slot;
}

void deallocateJoint(void* joint) noexcept {
    if constexpr (!kSlabs) {
        ::operator delete(joint);
        return;
    }
    if (!joint) {
        return;
    }
    Pool& p = pool();
    std::lock_guard<std::mutex> lock(p.mutex);
    Slab* s = slabOf(joint);
    --s->live;
    --p.live;
    if (s->live == 0) {
        if (s->listed) {
            p.unlink(s);
        }
        if (!p.spare) {
            // Kept, as good as new: a program that makes and deletes a few
            // joints over and over would otherwise map, fault and unmap a
            // 2 MiB page each time.
            s->freeSlots = nullptr;
            s->unused = kSlotsPerSlab;
            p.spare = s;
            return;
        }
        s->~Slab();
        std::free(s);
        --p.slabs;
        return;
    }
    auto* slot = static_cast<FreeSlot*>(joint);
    slot->next = s->freeSlots;
    s->freeSlots = slot;
    if (!s->listed) {
        p.link(s);
    }
}

JointAllocatorStats jointAllocatorStats() {
    Pool& p = pool();
    std::lock_guard<std::mutex> lock(p.mutex);
    return {p.slabs, p.live, p.spare ? std::size_t{1} : std::size_t{0}};
}

std::size_t jointsPerSlab() {
    return kSlotsPerSlab;
}

bool jointSlabsEnabled() {
    return kSlabs;
}

}  // namespace skel::detail

void* Joint::operator new(std::size_t size) {
    // A type derived from Joint is bigger than a slot: the general heap.
    return size == sizeof(Joint) ? skel::detail::allocateJoint() : ::operator new(size);
}

void Joint::operator delete(void* joint, std::size_t size) noexcept {
    if (size == sizeof(Joint)) {
        skel::detail::deallocateJoint(joint);
    } else {
        ::operator delete(joint);
    }
}
