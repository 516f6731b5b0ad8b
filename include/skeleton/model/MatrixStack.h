// MatrixStack: the current transformation and the ones it was built from.
//
// push(m) makes the new top the old top times m, so matrices pushed while
// walking down a joint tree compose parent-first; top() of an empty stack is
// the identity. This is the stack of the assignment's section 2.2; products
// are glm's.
//
// Copies are O(1). The assignment passes a MatrixStack *by value* down the
// recursion; with a stack that copied its storage that would be O(depth) per
// call and O(n^2) on a chain. Here all copies of a stack share one arena: a
// row of matrices where slot k is the product of the first k pushes, and a
// count of the live stacks at each depth. A copy only counts itself in, and a
// push writes slot depth + 1 in place when no other live stack is deeper than
// the pusher (nobody else can still need that slot). That is always the case in
// a recursive traversal, which therefore costs one matrix product per call.
// Otherwise (a copy pushing while another copy is deeper) the pusher first
// moves to an arena of its own, copying its `depth` matrices. So every copy
// behaves as an independent value: pushing on one never changes what another
// sees.
//
// The operations a traversal does for each joint and call (push, top, copy,
// destroy) are defined inline below.
//
// Not thread-safe: copies that share an arena must stay on one thread.
#pragma once

#include <cstddef>
#include <cstdint>
#include <glm/mat4x4.hpp>
#include <utility>
#include <vector>

class MatrixStack {
  public:
    MatrixStack() = default;
    MatrixStack(const MatrixStack& other);
    MatrixStack(MatrixStack&& other) noexcept;
    MatrixStack& operator=(MatrixStack other) noexcept;
    ~MatrixStack();

    // Removes every matrix: top() is the identity again. A stack that shares
    // its arena with no other copy keeps the arena's storage for its next
    // pushes (computeTransforms clears and reuses one stack every call).
    void clear();

    // Makes room for `depth` matrices in the arena this stack (and its copies)
    // push onto, so that pushes up to that depth never reallocate. Keep one
    // reserved stack and pass copies of it down a traversal to reuse the room
    // every time (computeTransforms does).
    void reserve(std::size_t depth);

    // New top = old top * m.
    void push(const glm::mat4& m);

    // Removes the top matrix. Popping an empty stack is allowed and does
    // nothing: it returns false and top() stays the identity.
    bool pop();

    // The product of every matrix pushed and not popped; identity when none.
    const glm::mat4& top() const;

    // Number of matrices pushed and not popped.
    std::size_t size() const;

  private:
    struct Arena {
        std::vector<glm::mat4> slots{glm::mat4(1.0f)};  // slots[0]: identity.
        std::vector<std::uint32_t> live{0};             // Live stacks per depth.
        std::uint32_t deepest = 0;                      // Greatest depth with live[depth] > 0.
    };

    static const glm::mat4 kIdentity;

    void makeArena();     // A fresh arena holding this empty stack.
    void detach();        // Moves to a private copy of the arena.
    bool lowerDeepest();  // Lowers `deepest`; true when no stack is left.
    void settle();        // lowerDeepest(), and frees an unused arena.
    void freeArena();
    void grow();   // One more slot (and live count) at the end of the arena.
    void leave();  // This stack stops using its arena.

    Arena* m_arena = nullptr;
    std::uint32_t m_depth = 0;
};

inline MatrixStack::MatrixStack(const MatrixStack& other)
    : m_arena(other.m_arena), m_depth(other.m_depth) {
    if (m_arena) {
        ++m_arena->live[m_depth];
    }
}

inline MatrixStack::MatrixStack(MatrixStack&& other) noexcept
    : m_arena(std::exchange(other.m_arena, nullptr)), m_depth(std::exchange(other.m_depth, 0)) {}

inline MatrixStack& MatrixStack::operator=(MatrixStack other) noexcept {
    std::swap(m_arena, other.m_arena);
    std::swap(m_depth, other.m_depth);
    return *this;
}

inline MatrixStack::~MatrixStack() {
    leave();
}

inline void MatrixStack::leave() {
    if (m_arena) {
        --m_arena->live[m_depth];
        settle();
        m_arena = nullptr;
        m_depth = 0;
    }
}

[[gnu::always_inline]] inline void MatrixStack::push(const glm::mat4& m) {
    if (!m_arena) {
        makeArena();
    } else if (m_arena->deepest > m_depth) {
        detach();
    }
    Arena& a = *m_arena;
    const std::uint32_t next = m_depth + 1;
    if (a.slots.size() == next) {
        grow();
    }
    --a.live[m_depth];
    ++a.live[next];
    a.deepest = next;
    m_depth = next;
    a.slots[next] = a.slots[next - 1] * m;
}

inline bool MatrixStack::pop() {
    if (m_depth == 0) {
        return false;
    }
    Arena& a = *m_arena;
    --a.live[m_depth];
    ++a.live[m_depth - 1];
    --m_depth;
    if (a.live[a.deepest] == 0) {
        settle();
    }
    return true;
}

// After a stack left depth `deepest` (popped, moved or died): walk `deepest`
// down to the deepest stack still alive. Each step undoes an earlier push, so
// this is amortised O(1).
inline bool MatrixStack::lowerDeepest() {
    Arena& a = *m_arena;
    while (a.deepest > 0 && a.live[a.deepest] == 0) {
        --a.deepest;
    }
    return a.deepest == 0 && a.live[0] == 0;
}

// The last stack to leave frees the arena.
inline void MatrixStack::settle() {
    if (lowerDeepest()) {
        freeArena();
    }
}

inline const glm::mat4& MatrixStack::top() const {
    return m_arena ? m_arena->slots[m_depth] : kIdentity;
}

inline std::size_t MatrixStack::size() const {
    return m_depth;
}
