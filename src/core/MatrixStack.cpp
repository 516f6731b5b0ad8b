#include "skeleton/MatrixStack.h"

#include <utility>
#include <vector>

namespace {
const glm::mat4 kIdentity{1.0f};
}

// One pushed matrix. `product` is the whole top at the time of the push, so
// top() is a lookup. `refs` counts the stacks whose top this is plus the nodes
// directly above it; a node with refs == 0 is dead.
struct MatrixStack::Arena {
    struct Node {
        glm::mat4 product;
        std::uint32_t below;
        std::uint32_t refs;
        std::uint32_t depth;
    };
    std::vector<Node> nodes;
    std::size_t users = 1;  // MatrixStack objects sharing this arena.
    std::size_t alive = 0;  // Nodes with refs > 0.
};

MatrixStack::MatrixStack(const MatrixStack& other) : m_arena(other.m_arena), m_top(other.m_top) {
    if (m_arena) {
        ++m_arena->users;
        if (m_top != kNone) {
            ++m_arena->nodes[m_top].refs;
        }
    }
}

MatrixStack::MatrixStack(MatrixStack&& other) noexcept
    : m_arena(std::exchange(other.m_arena, nullptr)), m_top(std::exchange(other.m_top, kNone)) {}

MatrixStack& MatrixStack::operator=(MatrixStack other) noexcept {
    std::swap(m_arena, other.m_arena);
    std::swap(m_top, other.m_top);
    return *this;
}

MatrixStack::~MatrixStack() {
    clear();
    if (m_arena && --m_arena->users == 0) {
        delete m_arena;
    }
}

void MatrixStack::clear() {
    release(m_top);
    m_top = kNone;
}

void MatrixStack::push(const glm::mat4& m) {
    if (!m_arena) {
        m_arena = new Arena;
    }
    // Compute before push_back: it may move the node top() refers to.
    const glm::mat4 product = top() * m;
    const std::uint32_t depth = static_cast<std::uint32_t>(size() + 1);
    // This stack's reference to the old top becomes the new node's link.
    m_arena->nodes.push_back({product, m_top, 1, depth});
    ++m_arena->alive;
    m_top = static_cast<std::uint32_t>(m_arena->nodes.size() - 1);
}

bool MatrixStack::pop() {
    if (m_top == kNone) {
        return false;
    }
    const std::uint32_t old = m_top;
    m_top = m_arena->nodes[old].below;
    if (m_top != kNone) {
        ++m_arena->nodes[m_top].refs;
    }
    release(old);
    return true;
}

const glm::mat4& MatrixStack::top() const {
    return m_top == kNone ? kIdentity : m_arena->nodes[m_top].product;
}

std::size_t MatrixStack::size() const {
    return m_top == kNone ? 0 : m_arena->nodes[m_top].depth;
}

std::size_t MatrixStack::arenaNodeCount() const {
    return m_arena ? m_arena->alive : 0;
}

// Drops one reference to `node`; a node that dies drops its link below. Dead
// nodes at the end of the arena are trimmed, so stack-like use keeps the arena
// as small as the deepest live stack.
void MatrixStack::release(std::uint32_t node) {
    if (!m_arena) {
        return;
    }
    auto& nodes = m_arena->nodes;
    while (node != kNone && --nodes[node].refs == 0) {
        --m_arena->alive;
        node = nodes[node].below;
    }
    while (!nodes.empty() && nodes.back().refs == 0) {
        nodes.pop_back();
    }
}
