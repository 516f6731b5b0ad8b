// What a render asked of the GL: while a DrawCounter lives, glad's entry
// points for the instanced draws (the renderer's joints and bones; the render
// target's resolve pass is a plain glDrawArrays) are wrapped to count them
// before they draw. Make one after the GL is loaded (sharedRenderer()).
#pragma once

#include <cstddef>
#include <vector>

#include "render/Gl.h"

namespace skeltest {

struct Draws {
    int calls = 0;                         // Instanced draw calls.
    std::size_t vertices = 0;              // Vertices (a mesh's indices) times instances.
    std::vector<GLsizei> meshIndexCounts;  // The index count of each mesh draw.
};

class DrawCounter {
  public:
    DrawCounter()
        : m_arrays(glad_glDrawArraysInstanced), m_elements(glad_glDrawElementsInstancedBaseVertex) {
        state() = State{{}, m_arrays, m_elements};
        glad_glDrawArraysInstanced = &countArrays;
        glad_glDrawElementsInstancedBaseVertex = &countElements;
    }
    ~DrawCounter() {
        glad_glDrawArraysInstanced = m_arrays;
        glad_glDrawElementsInstancedBaseVertex = m_elements;
    }
    DrawCounter(const DrawCounter&) = delete;
    DrawCounter& operator=(const DrawCounter&) = delete;

    // What was drawn since the counter was made or last reset.
    const Draws& draws() const { return state().draws; }
    void reset() { state().draws = Draws{}; }

  private:
    struct State {
        Draws draws;
        PFNGLDRAWARRAYSINSTANCEDPROC arrays = nullptr;
        PFNGLDRAWELEMENTSINSTANCEDBASEVERTEXPROC elements = nullptr;
    };
    static State& state() {
        static State s;
        return s;
    }
    static void GLAD_API_PTR countArrays(GLenum mode, GLint first, GLsizei count,
                                         GLsizei instances) {
        ++state().draws.calls;
        state().draws.vertices +=
            static_cast<std::size_t>(count) * static_cast<std::size_t>(instances);
        state().arrays(mode, first, count, instances);
    }
    static void GLAD_API_PTR countElements(GLenum mode, GLsizei count, GLenum type,
                                           const void* indices, GLsizei instances,
                                           GLint baseVertex) {
        ++state().draws.calls;
        state().draws.vertices +=
            static_cast<std::size_t>(count) * static_cast<std::size_t>(instances);
        state().draws.meshIndexCounts.push_back(count);
        state().elements(mode, count, type, indices, instances, baseVertex);
    }

    PFNGLDRAWARRAYSINSTANCEDPROC m_arrays;
    PFNGLDRAWELEMENTSINSTANCEDBASEVERTEXPROC m_elements;
};

}  // namespace skeltest
