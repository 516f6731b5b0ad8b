#include "skeleton/MatrixStack.h"

const glm::mat4 MatrixStack::kIdentity{1.0f};

void MatrixStack::makeArena() {
    m_arena = new Arena;
    m_arena->live[0] = 1;
    m_depth = 0;
}

// Another live stack is deeper than this one, so slot m_depth + 1 is still
// theirs: take a private arena with this stack's own matrices.
void MatrixStack::detach() {
    Arena* mine = new Arena;
    mine->slots.assign(m_arena->slots.begin(), m_arena->slots.begin() + m_depth + 1);
    mine->live.assign(m_depth + 1, 0);
    mine->live[m_depth] = 1;
    mine->deepest = m_depth;
    --m_arena->live[m_depth];
    settle();
    m_arena = mine;
}

void MatrixStack::reserve(std::size_t depth) {
    if (!m_arena) {
        makeArena();
    }
    m_arena->slots.reserve(depth + 1);
    m_arena->live.reserve(depth + 1);
}

// After a stack left depth `deepest` (popped, moved or died): walk `deepest`
// down to the deepest stack still alive. Each step undoes an earlier push, so
// this is amortised O(1).
bool MatrixStack::lowerDeepest() {
    Arena& a = *m_arena;
    while (a.deepest > 0 && a.live[a.deepest] == 0) {
        --a.deepest;
    }
    return a.deepest == 0 && a.live[0] == 0;
}

// The last stack to leave frees the arena.
void MatrixStack::settle() {
    if (lowerDeepest()) {
        delete m_arena;
    }
}

void MatrixStack::clear() {
    if (!m_arena) {
        return;
    }
    --m_arena->live[m_depth];
    m_depth = 0;
    if (lowerDeepest()) {
        m_arena->live[0] = 1;  // The only user: stay, with the storage.
    } else {
        m_arena = nullptr;  // Shared: leave it to the other copies.
    }
}

std::size_t MatrixStack::arenaSlotsInUse() const {
    return m_arena ? m_arena->deepest : 0;
}
