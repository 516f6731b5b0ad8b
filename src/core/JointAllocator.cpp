#include "JointAllocator.h"

#include <cstdint>
#include <cstdlib>
#include <limits>
#include <mutex>
#include <new>
#include <utility>

#include "HugePages.h"
#include "skeleton/Joint.h"

#if defined(__has_include)
#if __has_include(<sys/single_threaded.h>)
#include <sys/single_threaded.h>
#define SKELETON_KNOWS_SINGLE_THREADED 1
#endif
#endif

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

// A slab is one aligned 2 MiB block: this header, then slots of one size. A
// slot's slab is found by rounding its address down to kSlabBytes.
struct Slab {
    Slab* prev = nullptr;  // In its pool's list of slabs with a free slot.
    Slab* next = nullptr;
    FreeSlot* freeSlots = nullptr;  // Slots freed since.
    std::size_t unused = 0;         // Slots never handed out, at the end.
    std::size_t live = 0;
    bool listed = false;
};

// Set while this thread holds every pool's lock (JointAllocationScope).
thread_local int t_scopeDepth = 0;

// The pools' lock, taken only when the process has more than one thread and
// this thread does not hold every pool already (JointAllocationScope). A load
// of a 10^6-joint model makes 1.7 million joints and lists, and its deletion
// frees them; an uncontended lock and unlock for each cost about 20 ms of
// the load and 20 of the deletion. So a process with one thread takes none,
// and a load's build and a model's deletion take each pool's lock once for
// all of it (in a process that had started a thread: load 143-176 -> 139-145
// ms, deletion 30-32 -> 8-12 ms). glibc clears __libc_single_threaded before
// a second thread starts, and only the one thread there is can start it, so
// no pool operation is under way then (libstdc++'s shared_ptr counts the
// same way).
class PoolLock {
  public:
    explicit PoolLock(std::mutex& m)
        : m_mutex(m), m_locked(!singleThreaded() && t_scopeDepth == 0) {
        if (m_locked) {
            m_mutex.lock();
        }
    }
    ~PoolLock() {
        if (m_locked) {
            m_mutex.unlock();
        }
    }
    PoolLock(const PoolLock&) = delete;
    PoolLock& operator=(const PoolLock&) = delete;

  private:
    static bool singleThreaded() {
#ifdef SKELETON_KNOWS_SINGLE_THREADED
        return __libc_single_threaded != 0;
#else
        return false;
#endif
    }
    std::mutex& m_mutex;
    const bool m_locked;
};

constexpr std::size_t roundUp(std::size_t n, std::size_t to) {
    return (n + to - 1) / to * to;
}

// The slabs of one slot size. Slabs with at least one free slot are listed,
// most recently used first; full slabs are on no list, and a slab is found
// again from any of its slots.
class Pool {
  public:
    explicit Pool(std::size_t slotBytes)
        : m_slot(slotBytes),
          m_first(roundUp(sizeof(Slab), slotBytes)),
          m_slotsPerSlab((kSlabBytes - roundUp(sizeof(Slab), slotBytes)) / slotBytes) {}

    std::size_t slotsPerSlab() const { return m_slotsPerSlab; }

    void* allocate() {
        PoolLock lock(m_mutex);
        Slab* s = m_open;
        if (!s && m_spare) {
            s = std::exchange(m_spare, nullptr);
            link(s);
        }
        if (!s) {
            void* block = std::aligned_alloc(kSlabBytes, kSlabBytes);
            if (!block) {
                throw std::bad_alloc();
            }
            adviseHugePages(block, kSlabBytes, true);
            s = new (block) Slab;
            s->unused = m_slotsPerSlab;
            link(s);
            ++m_slabs;
        }
        void* slot;
        if (s->freeSlots) {
            slot = s->freeSlots;
            s->freeSlots = s->freeSlots->next;
        } else {
            slot = reinterpret_cast<char*>(s) + m_first + (m_slotsPerSlab - s->unused) * m_slot;
            --s->unused;
        }
        ++s->live;
        ++m_live;
        if (!s->freeSlots && s->unused == 0) {
            unlink(s);
        }
        return slot;
    }

    void deallocate(void* slot) noexcept {
        PoolLock lock(m_mutex);
        Slab* s =
            reinterpret_cast<Slab*>(reinterpret_cast<std::uintptr_t>(slot) & ~(kSlabBytes - 1));
        --s->live;
        --m_live;
        if (s->live == 0) {
            if (s->listed) {
                unlink(s);
            }
            if (!m_spare) {
                // Kept, as good as new: a program that makes and deletes a
                // few joints over and over would otherwise map, fault and
                // unmap a 2 MiB page each time.
                s->freeSlots = nullptr;
                s->unused = m_slotsPerSlab;
                m_spare = s;
                return;
            }
            s->~Slab();
            std::free(s);
            --m_slabs;
            return;
        }
        auto* freed = static_cast<FreeSlot*>(slot);
        freed->next = s->freeSlots;
        s->freeSlots = freed;
        if (!s->listed) {
            link(s);
        }
    }

    std::mutex& mutex() { return m_mutex; }

    SlabStats stats() {
        PoolLock lock(m_mutex);
        return {m_slabs, m_live, m_spare ? std::size_t{1} : std::size_t{0}};
    }

  private:
    void link(Slab* s) {
        s->prev = nullptr;
        s->next = m_open;
        if (m_open) {
            m_open->prev = s;
        }
        m_open = s;
        s->listed = true;
    }
    void unlink(Slab* s) {
        (s->prev ? s->prev->next : m_open) = s->next;
        if (s->next) {
            s->next->prev = s->prev;
        }
        s->listed = false;
    }

    const std::size_t m_slot;
    const std::size_t m_first;  // Offset of the first slot.
    const std::size_t m_slotsPerSlab;
    std::mutex m_mutex;
    Slab* m_open = nullptr;
    Slab* m_spare = nullptr;  // One emptied slab kept for the next slots.
    std::size_t m_slabs = 0;  // Including the spare.
    std::size_t m_live = 0;
};

constexpr std::size_t kJointSlot = roundUp(sizeof(Joint), alignof(std::max_align_t));
static_assert(kJointSlot >= sizeof(FreeSlot));

// Never destroyed: joints and their lists may outlive statics.
Pool& jointPool() {
    static Pool* p = new Pool(kJointSlot);
    return *p;
}

// Children lists of 1, 2, 4, ... kListClasses pointers' worth of bytes.
constexpr std::size_t kListClasses = 6;
constexpr std::size_t kSmallestList = sizeof(Joint*);
static_assert(kSmallestList >= sizeof(FreeSlot));

Pool& listPool(std::size_t sizeClass) {
    static Pool* pools[kListClasses] = {new Pool(kSmallestList << 0), new Pool(kSmallestList << 1),
                                        new Pool(kSmallestList << 2), new Pool(kSmallestList << 3),
                                        new Pool(kSmallestList << 4), new Pool(kSmallestList << 5)};
    return *pools[sizeClass];
}

// The class of a list of `bytes`, or kListClasses when it is too big for one:
// the c with kSmallestList << c the smallest power of two that holds it.
std::size_t listClass(std::size_t bytes) {
    if (bytes <= kSmallestList) {
        return 0;
    }
    const std::size_t c = static_cast<std::size_t>(std::numeric_limits<unsigned long long>::digits -
                                                   __builtin_clzll((bytes - 1) / kSmallestList));
    return c < kListClasses ? c : kListClasses;
}

constexpr bool kSlabs = SKELETON_JOINT_SLABS != 0;

// Every pool's lock, in one order: the joints', then the lists' by class.
template <class F>
void forEachPoolMutex(F f) {
    f(jointPool().mutex());
    for (std::size_t c = 0; c < kListClasses; ++c) {
        f(listPool(c).mutex());
    }
}

}  // namespace

// The locks are taken even while the process has one thread: one that
// starts during the scope must find them held.
JointAllocationScope::JointAllocationScope() {
    if (kSlabs && t_scopeDepth++ == 0) {
        forEachPoolMutex([](std::mutex& m) { m.lock(); });
    }
}

JointAllocationScope::~JointAllocationScope() {
    if (kSlabs && --t_scopeDepth == 0) {
        forEachPoolMutex([](std::mutex& m) { m.unlock(); });
    }
}

void* allocateJoint() {
    if constexpr (!kSlabs) {
        return ::operator new(sizeof(Joint));
    }
    return jointPool().allocate();
}

void deallocateJoint(void* joint) noexcept {
    if constexpr (!kSlabs) {
        ::operator delete(joint);
        return;
    }
    if (joint) {
        jointPool().deallocate(joint);
    }
}

SlabStats jointAllocatorStats() {
    return jointPool().stats();
}

std::size_t jointsPerSlab() {
    return jointPool().slotsPerSlab();
}

bool jointSlabsEnabled() {
    return kSlabs;
}

void* allocateJointList(std::size_t bytes) {
    const std::size_t c = listClass(bytes);
    if (!kSlabs || c == kListClasses) {
        return ::operator new(bytes);
    }
    return listPool(c).allocate();
}

void deallocateJointList(void* list, std::size_t bytes) noexcept {
    const std::size_t c = listClass(bytes);
    if (!kSlabs || c == kListClasses) {
        ::operator delete(list);
        return;
    }
    listPool(c).deallocate(list);
}

SlabStats jointListStats(std::size_t pointers) {
    const std::size_t c = listClass(pointers * sizeof(Joint*));
    return kSlabs && c < kListClasses ? listPool(c).stats() : SlabStats{};
}

std::size_t jointListsPerSlab(std::size_t pointers) {
    const std::size_t c = listClass(pointers * sizeof(Joint*));
    return kSlabs && c < kListClasses ? listPool(c).slotsPerSlab() : 0;
}

std::size_t largestSlabList() {
    return kSlabs ? (kSmallestList << (kListClasses - 1)) / sizeof(Joint*) : 0;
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
