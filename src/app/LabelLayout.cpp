#include "app/LabelLayout.h"

namespace skel::app {

namespace {

struct Box {
    glm::vec2 lo, hi;
    bool overlaps(const Box& o) const {
        return lo.x < o.hi.x && o.lo.x < hi.x && lo.y < o.hi.y && o.lo.y < hi.y;
    }
};

}  // namespace

std::vector<PlacedLabel> placeLabels(const std::vector<LabelBox>& labels, float gap) {
    std::vector<PlacedLabel> out(labels.size());
    std::vector<Box> placed;
    placed.reserve(labels.size());
    for (std::size_t i = 0; i < labels.size(); ++i) {
        const glm::vec2 a = labels[i].anchor, s = labels[i].size;
        const glm::vec2 spots[] = {
            {a.x + gap, a.y - gap - s.y},
            {a.x + gap, a.y + gap},
            {a.x - gap - s.x, a.y - gap - s.y},
            {a.x - gap - s.x, a.y + gap},
        };
        for (const glm::vec2& corner : spots) {
            const Box box{corner, corner + s};
            bool free = true;
            for (const Box& p : placed) {
                free = free && !box.overlaps(p);
            }
            if (free) {
                placed.push_back(box);
                out[i] = PlacedLabel{true, corner};
                break;
            }
        }
    }
    return out;
}

}  // namespace skel::app
