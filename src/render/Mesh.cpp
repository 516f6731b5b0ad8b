#include "render/Mesh.h"

#include <cmath>
#include <glm/gtc/constants.hpp>

namespace skel::render {

int detailLevel(float radiusPixels) {
    for (std::size_t i = 0; i < kSliceLevels.size(); ++i) {
        const float n = static_cast<float>(kSliceLevels[i]);
        if (radiusPixels * (1.0f - std::cos(glm::pi<float>() / n)) <= kMaxOutlineErrorPx) {
            return static_cast<int>(i);
        }
    }
    return static_cast<int>(kSliceLevels.size()) - 1;
}

}  // namespace skel::render
