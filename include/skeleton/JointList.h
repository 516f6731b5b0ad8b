// JointList: the type of Joint::children, a std::vector<Joint*> whose storage
// comes from the core's slabs of small lists instead of one heap block each
// (src/core/JointAllocator.h says why and what it saves). It is used as any
// vector of Joint* is: push_back, size, [], range-for. Only its allocator
// differs, so a std::vector<Joint*> is a different type: copy one into the
// other with `JointList(v.begin(), v.end())`.
#pragma once

#include <cstddef>
#include <new>
#include <vector>

struct Joint;

namespace skel {

namespace detail {
void* allocateJointList(std::size_t bytes);
void deallocateJointList(void* list, std::size_t bytes) noexcept;
}  // namespace detail

template <class T>
struct JointListAllocator {
    using value_type = T;

    JointListAllocator() = default;
    template <class U>
    JointListAllocator(const JointListAllocator<U>&) noexcept {}

    T* allocate(std::size_t n) {
        if (n > static_cast<std::size_t>(-1) / sizeof(T)) {
            throw std::bad_array_new_length();
        }
        return static_cast<T*>(detail::allocateJointList(n * sizeof(T)));
    }
    void deallocate(T* p, std::size_t n) noexcept { detail::deallocateJointList(p, n * sizeof(T)); }

    template <class U>
    bool operator==(const JointListAllocator<U>&) const noexcept {
        return true;
    }
    template <class U>
    bool operator!=(const JointListAllocator<U>&) const noexcept {
        return false;
    }
};

}  // namespace skel

using JointList = std::vector<Joint*, skel::JointListAllocator<Joint*>>;
