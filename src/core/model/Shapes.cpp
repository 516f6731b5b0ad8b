#include "skeleton/model/Shapes.h"

#include <cmath>
#include <glm/gtc/constants.hpp>

namespace skel {

MeshData makeSphere(int slices, int stacks) {
    MeshData m;
    m.vertices.reserve(static_cast<std::size_t>((stacks + 1) * (slices + 1)));
    for (int i = 0; i <= stacks; ++i) {
        const float theta = glm::pi<float>() * static_cast<float>(i) / static_cast<float>(stacks);
        for (int j = 0; j <= slices; ++j) {
            const float phi =
                glm::two_pi<float>() * static_cast<float>(j) / static_cast<float>(slices);
            const glm::vec3 p(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                              std::cos(theta));
            m.vertices.push_back({p, p});
        }
    }
    const auto at = [slices](int i, int j) {
        return static_cast<std::uint32_t>(i * (slices + 1) + j);
    };
    for (int i = 0; i < stacks; ++i) {
        for (int j = 0; j < slices; ++j) {
            // Ring i is nearer the +z pole; the quad's triangles that would
            // collapse at a pole are left out.
            if (i != 0) {
                m.indices.insert(m.indices.end(), {at(i, j), at(i + 1, j), at(i, j + 1)});
            }
            if (i != stacks - 1) {
                m.indices.insert(m.indices.end(), {at(i, j + 1), at(i + 1, j), at(i + 1, j + 1)});
            }
        }
    }
    return m;
}

MeshData makeCylinder(int slices) {
    MeshData m;
    m.vertices.reserve(static_cast<std::size_t>(4 * slices + 6));
    const auto angle = [slices](int j) {
        return glm::two_pi<float>() * static_cast<float>(j) / static_cast<float>(slices);
    };
    // Side: a bottom and a top vertex per slice edge, radial normals.
    for (int j = 0; j <= slices; ++j) {
        const glm::vec3 n(std::cos(angle(j)), std::sin(angle(j)), 0.0f);
        m.vertices.push_back({n + glm::vec3(0, 0, -0.5f), n});
        m.vertices.push_back({n + glm::vec3(0, 0, 0.5f), n});
    }
    for (int j = 0; j < slices; ++j) {
        const auto b0 = static_cast<std::uint32_t>(2 * j), t0 = b0 + 1, b1 = b0 + 2, t1 = b0 + 3;
        m.indices.insert(m.indices.end(), {b0, b1, t0, t0, b1, t1});
    }
    // Caps: a centre and a rim, with flat normals.
    for (const float z : {-0.5f, 0.5f}) {
        const glm::vec3 n(0, 0, z < 0 ? -1.0f : 1.0f);
        const auto centre = static_cast<std::uint32_t>(m.vertices.size());
        m.vertices.push_back({glm::vec3(0, 0, z), n});
        for (int j = 0; j <= slices; ++j) {
            m.vertices.push_back({glm::vec3(std::cos(angle(j)), std::sin(angle(j)), z), n});
        }
        for (int j = 0; j < slices; ++j) {
            const std::uint32_t a = centre + 1 + static_cast<std::uint32_t>(j), b = a + 1;
            if (z < 0) {
                m.indices.insert(m.indices.end(), {centre, b, a});
            } else {
                m.indices.insert(m.indices.end(), {centre, a, b});
            }
        }
    }
    return m;
}

}  // namespace skel
