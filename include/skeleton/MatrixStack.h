// MatrixStack: the current transformation and the ones it was built from.
//
// push(m) makes the new top the old top times m, so matrices pushed while
// walking down a joint tree compose parent-first; top() of an empty stack is
// the identity. This is the stack of the assignment's section 2.2.
//
// Copies are O(1). The assignment passes a MatrixStack *by value* down the
// recursion; with a stack that copied its storage that would be O(depth) per
// call and O(n^2) on a chain. Here all copies of a stack share one arena of
// immutable nodes (matrix + link to the node below), each copy holds only the
// index of its own top, and nodes are reference counted so the arena shrinks
// again as copies pop or die. Every copy still behaves as an independent value:
// pushing on one never changes what another sees.
//
// Not thread-safe: copies that share an arena must stay on one thread.
#pragma once

#include <cstddef>
#include <cstdint>
#include <glm/mat4x4.hpp>

class MatrixStack {
  public:
    MatrixStack() = default;
    MatrixStack(const MatrixStack& other);
    MatrixStack(MatrixStack&& other) noexcept;
    MatrixStack& operator=(MatrixStack other) noexcept;
    ~MatrixStack();

    // Removes every matrix: top() is the identity again.
    void clear();

    // New top = old top * m.
    void push(const glm::mat4& m);

    // Removes the top matrix. Popping an empty stack is allowed and does
    // nothing: it returns false and top() stays the identity.
    bool pop();

    // The product of every matrix pushed and not popped; identity when none.
    const glm::mat4& top() const;

    // Number of matrices pushed and not popped.
    std::size_t size() const;

    // Number of nodes alive in the arena this stack shares with its copies
    // (for tests: proves that popping and destroying copies frees memory).
    std::size_t arenaNodeCount() const;

  private:
    struct Arena;
    static constexpr std::uint32_t kNone = UINT32_MAX;

    void release(std::uint32_t node);

    Arena* m_arena = nullptr;
    std::uint32_t m_top = kNone;
};
