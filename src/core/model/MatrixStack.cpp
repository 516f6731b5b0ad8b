#include "skeleton/model/MatrixStack.h"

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

// Out of line, so that the recursion's frames do not each hold room for it.
void MatrixStack::grow() {
    m_arena->slots.emplace_back();
    m_arena->live.push_back(0);
}

void MatrixStack::freeArena() {
    delete m_arena;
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
