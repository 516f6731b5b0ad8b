#include "skeleton/posing/Mirror.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <unordered_map>

#include "skeleton/model/Bounds.h"
#include "skeleton/model/SkeletalModel.h"

namespace skel {

namespace {

constexpr std::size_t kCandidateJoints = 64;  // Joints nearest the root whose pairs propose planes.
constexpr std::size_t kMaxPlanes = 32;

glm::vec3 reflect(const glm::vec3& v, const glm::vec3& n) {
    return v - 2.0f * glm::dot(v, n) * n;
}

// The joints breadth-first from the root: parents before children, by depth.
std::vector<int> byDepth(const SkeletalModel& model) {
    std::vector<int> order;
    if (model.empty()) {
        return order;
    }
    order.push_back(model.rootIndex());
    for (std::size_t i = 0; i < order.size(); ++i) {
        for (const Joint* child : model.joint(order[i]).children) {
            order.push_back(child->index);
        }
    }
    return order;
}

// A child joint's place in OffsetGrid: its parent and the cell of its offset.
// Keys are compared whole, so two keys that hash alike never share a list.
struct CellKey {
    int parent;
    glm::ivec3 cell;
    bool operator==(const CellKey& other) const {
        return parent == other.parent && cell == other.cell;
    }
};

struct CellKeyHash {
    std::size_t operator()(const CellKey& k) const {
        std::uint64_t h = static_cast<std::uint64_t>(k.parent) * 0x9E3779B97F4A7C15ull;
        for (int i = 0; i < 3; ++i) {
            h = (h ^ static_cast<std::uint32_t>(k.cell[i])) * 0x100000001B3ull;
        }
        return static_cast<std::size_t>(h);
    }
};

// Joints by their parent and the cell of their offset, for finding a
// reflected offset among the children of a joint in constant time.
class OffsetGrid {
  public:
    OffsetGrid(const SkeletalModel& model, float cell) : m_cell(cell) {
        for (std::size_t j = 0; j < model.jointCount(); ++j) {
            const int p = model.parent(static_cast<int>(j));
            if (p >= 0) {
                m_cells[{p, cellOf(model.offset(static_cast<int>(j)))}].push_back(
                    static_cast<int>(j));
            }
        }
    }

    // Calls f(joint) for each child of `parent` whose offset is within a cell
    // of `offset`, cell by cell and in file order within a cell.
    template <class F>
    void near(int parent, const glm::vec3& offset, F&& f) const {
        const glm::ivec3 c = cellOf(offset);
        for (int dx = -1; dx <= 1; ++dx) {
            for (int dy = -1; dy <= 1; ++dy) {
                for (int dz = -1; dz <= 1; ++dz) {
                    const auto it = m_cells.find({parent, c + glm::ivec3(dx, dy, dz)});
                    if (it != m_cells.end()) {
                        for (const int j : it->second) {
                            f(j);
                        }
                    }
                }
            }
        }
    }

  private:
    glm::ivec3 cellOf(const glm::vec3& v) const {
        const glm::vec3 c = glm::floor(v / m_cell);
        const glm::vec3 lim(1e9f);
        return glm::ivec3(glm::clamp(c, -lim, lim));
    }

    float m_cell;
    std::unordered_map<CellKey, std::vector<int>, CellKeyHash> m_cells;
};

struct Pairing {
    std::vector<int> partner;
    int pairs = 0, onPlane = 0, unpaired = 0;
};

// The pairing across the plane of normal `n`. Several children of a joint
// may fit one reflection (CMU's root has LHipJoint, RHipJoint and LowerBack
// all at offset 0), so each fit is weighed by how much of the two subtrees
// pairs below it: the candidate pairs are found top-down (children of a
// candidate pair whose offsets reflect), scored bottom-up (1 on the plane, 2
// for a pair, plus the best disjoint choice of child pairs, greedily by
// score), and the best choice is read top-down from the root.
Pairing pairAcross(const SkeletalModel& model, const OffsetGrid& grid, const glm::vec3& n,
                   float tol) {
    struct Candidate {
        int a, b;  // a <= b when on the same side of the tree (a == b: on the plane)
        int score = 0;
        std::vector<int> kids;  // Candidate pairs of their children.
        std::vector<int> chosen;
    };
    std::vector<Candidate> cands;
    cands.push_back({model.rootIndex(), model.rootIndex(), 0, {}, {}});
    for (std::size_t i = 0; i < cands.size(); ++i) {
        const int a = cands[i].a;
        const int b = cands[i].b;
        for (const Joint* child : model.joint(a).children) {
            const int x = child->index;
            const glm::vec3 want = reflect(model.offset(x), n);
            grid.near(b, want, [&](int y) {
                // A partner's parent is the parent's partner: y must be b's.
                if (model.parent(y) == b && (a != b || x <= y) &&
                    glm::length(model.offset(y) - want) <= tol) {
                    cands[i].kids.push_back(static_cast<int>(cands.size()));
                    cands.push_back({x, y, 0, {}, {}});
                }
            });
        }
    }
    std::vector<std::size_t> used(model.jointCount(), 0);  // Stamp: the candidate i + 1 using it.
    for (std::size_t i = cands.size(); i-- > 0;) {
        Candidate& c = cands[i];
        std::stable_sort(c.kids.begin(), c.kids.end(),
                         [&](int x, int y) { return cands[x].score > cands[y].score; });
        c.score = c.a == c.b ? 1 : 2;
        for (const int k : c.kids) {
            const int x = cands[k].a;
            const int y = cands[k].b;
            if (used[x] != i + 1 && used[y] != i + 1) {
                used[x] = used[y] = i + 1;
                c.chosen.push_back(k);
                c.score += cands[k].score;
            }
        }
    }
    Pairing out;
    out.partner.assign(model.jointCount(), -1);
    std::vector<int> todo = {0};
    while (!todo.empty()) {
        const Candidate& c = cands[todo.back()];
        todo.pop_back();
        out.partner[c.a] = c.b;
        out.partner[c.b] = c.a;
        todo.insert(todo.end(), c.chosen.begin(), c.chosen.end());
    }
    for (std::size_t j = 0; j < out.partner.size(); ++j) {
        const int q = out.partner[j];
        if (q < 0) {
            ++out.unpaired;
        } else if (q == static_cast<int>(j)) {
            ++out.onPlane;
        } else if (q > static_cast<int>(j)) {
            ++out.pairs;
        }
    }
    return out;
}

// The normals to try: the axes, then the bisecting planes through the root
// of same-depth pairs among the joints nearest the root.
std::vector<glm::vec3> candidatePlanes(const SkeletalModel& model, const std::vector<int>& order,
                                       const std::vector<glm::vec3>& pos, float tol) {
    std::vector<glm::vec3> planes = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    const glm::vec3 root = pos[model.rootIndex()];
    const std::size_t m = std::min(order.size(), kCandidateJoints);
    for (std::size_t a = 0; a < m && planes.size() < kMaxPlanes; ++a) {
        for (std::size_t b = a + 1; b < m && planes.size() < kMaxPlanes; ++b) {
            const int i = order[a];
            const int j = order[b];
            const glm::vec3 d = pos[i] - pos[j];
            if (model.depth(i) != model.depth(j) || glm::length(d) <= tol) {
                continue;
            }
            const glm::vec3 n = glm::normalize(d);
            if (std::abs(glm::dot((pos[i] + pos[j]) * 0.5f - root, n)) > tol / 2) {
                continue;
            }
            const bool known = std::any_of(planes.begin(), planes.end(), [&](const glm::vec3& o) {
                return std::abs(glm::dot(o, n)) > 1.0f - 1e-5f;
            });
            if (!known) {
                planes.push_back(n);
            }
        }
    }
    return planes;
}

// Each joint's side of the plane: +1 where the normal points, -1 opposite, 0
// on the plane or unpaired. A pair whose rest positions coincide takes the
// side of its first child pair that has one.
std::vector<int> sides(const SkeletalModel& model, const Symmetry& s) {
    const std::vector<int> order = byDepth(model);
    const std::vector<glm::vec3> pos = restPositions(model);
    const Bounds box = restBounds(model);
    const glm::vec3 size = box.size();
    const float tol = kMirrorTolerance * std::max({size.x, size.y, size.z});
    std::vector<int> side(model.jointCount(), 0);
    for (auto it = order.rbegin(); it != order.rend(); ++it) {
        const int c = *it;
        const int p = s.partner[c];
        if (p < 0 || p == c) {
            continue;
        }
        const float g = glm::dot(pos[c] - pos[p], s.normal);
        if (std::abs(g) > tol / 2) {
            side[c] = g > 0 ? 1 : -1;
            continue;
        }
        for (const Joint* child : model.joint(c).children) {
            if (side[child->index] != 0) {
                side[c] = side[child->index];
                break;
            }
        }
    }
    return side;
}

bool startsWithNoCase(const std::string& s, std::size_t at, const char* word) {
    for (std::size_t i = 0; word[i]; ++i) {
        if (at + i >= s.size() || std::tolower(static_cast<unsigned char>(s[at + i])) != word[i]) {
            return false;
        }
    }
    return true;
}

}  // namespace

int nameSide(const std::string& name) {
    for (std::size_t i = 0; i < name.size(); ++i) {
        if (startsWithNoCase(name, i, "left")) {
            return 1;
        }
        if (startsWithNoCase(name, i, "right")) {
            return -1;
        }
    }
    const auto upper = [](char c) { return std::isupper(static_cast<unsigned char>(c)) != 0; };
    const auto is = [](char c, char letter) {
        return std::tolower(static_cast<unsigned char>(c)) == letter;
    };
    const std::size_t n = name.size();
    if (n >= 2) {
        // L_Arm, r_arm, LThumb; Arm.L, arm_r.
        const bool prefix = name[1] == '_' || name[1] == '.' || (upper(name[0]) && upper(name[1]));
        if (prefix && (is(name[0], 'l') || is(name[0], 'r'))) {
            return is(name[0], 'l') ? 1 : -1;
        }
        const char sep = name[n - 2];
        if ((sep == '_' || sep == '.') && (is(name[n - 1], 'l') || is(name[n - 1], 'r'))) {
            return is(name[n - 1], 'l') ? 1 : -1;
        }
    }
    return 0;
}

std::string Symmetry::describe() const {
    if (!found) {
        return "no mirror symmetry found";
    }
    char buf[160];
    std::string plane;
    for (int axis = 0; axis < 3; ++axis) {
        if (std::abs(normal[axis]) == 1.0f) {
            std::snprintf(buf, sizeof buf, "plane %c = %g ", 'x' + axis,
                          static_cast<double>(origin[axis]));
            plane = buf;
        }
    }
    std::snprintf(buf, sizeof buf,
                  "%sthrough the root (normal %g %g %g): %d pair%s, %d on the plane",
                  plane.empty() ? "plane " : plane.c_str(), static_cast<double>(normal.x),
                  static_cast<double>(normal.y), static_cast<double>(normal.z), pairs,
                  pairs == 1 ? "" : "s", onPlane);
    std::string text = buf;
    if (unpaired > 0) {
        text += ", " + std::to_string(unpaired) + " unpaired";
    }
    return text;
}

Symmetry findSymmetry(const SkeletalModel& model) {
    Symmetry best;
    if (model.empty()) {
        return best;
    }
    const std::vector<int> order = byDepth(model);
    const std::vector<glm::vec3> pos = restPositions(model);
    const glm::vec3 size = restBounds(model).size();
    const float tol = kMirrorTolerance * std::max({size.x, size.y, size.z});
    best.origin = pos[model.rootIndex()];
    best.partner.assign(model.jointCount(), -1);
    best.unpaired = static_cast<int>(model.jointCount());
    if (!(tol > 0.0f)) {
        return best;  // A figure of one point.
    }
    const OffsetGrid grid(model, tol);
    for (const glm::vec3& n : candidatePlanes(model, order, pos, tol)) {
        Pairing p = pairAcross(model, grid, n, tol);
        if (p.pairs > best.pairs ||
            (p.pairs == best.pairs && p.pairs > 0 && p.onPlane > best.onPlane)) {
            best.found = true;
            best.normal = n;
            best.partner = std::move(p.partner);
            best.pairs = p.pairs;
            best.onPlane = p.onPlane;
            best.unpaired = p.unpaired;
            if (best.unpaired == 0) {
                break;
            }
        }
    }
    if (!best.found) {
        return best;
    }
    // Orient: names that say Left vote for their side; else +x-ish.
    const std::vector<int> side = sides(model, best);
    int votes = 0;
    for (std::size_t j = 0; j < model.jointCount(); ++j) {
        const int p = best.partner[j];
        if (p >= 0 && p != static_cast<int>(j)) {
            const int a = nameSide(model.jointName(static_cast<int>(j)));
            if (a != 0 && a == -nameSide(model.jointName(p))) {
                votes += a * side[j];
            }
        }
    }
    bool flip = votes < 0;
    if (votes == 0) {
        const glm::vec3 a = glm::abs(best.normal);
        const int largest = a.x >= a.y && a.x >= a.z ? 0 : (a.y >= a.z ? 1 : 2);
        flip = best.normal[largest] < 0;
    }
    if (flip) {
        best.normal = -best.normal;
    }
    return best;
}

bool mirrorPose(const SkeletalModel& model, const Symmetry& symmetry, MirrorMode mode, Pose& out,
                Diagnostic* diag) {
    if (!symmetry.found) {
        return fail(diag, model.sourceName(), 0,
                    "no mirror symmetry found: no plane through the root maps a joint onto "
                    "another");
    }
    if (symmetry.partner.size() != model.jointCount()) {
        return fail(diag, model.sourceName(), 0,
                    "the symmetry is of " + std::to_string(symmetry.partner.size()) +
                        " joints, the model has " + std::to_string(model.jointCount()));
    }
    const glm::vec3 n = glm::normalize(symmetry.normal);
    const glm::mat3 m = glm::mat3(1.0f) - 2.0f * glm::outerProduct(n, n);
    const std::vector<int> side = sides(model, symmetry);
    Pose pose = model.pose();
    for (std::size_t i = 0; i < model.jointCount(); ++i) {
        const int j = static_cast<int>(i);
        const int p = symmetry.partner[i];
        if (p < 0) {
            continue;
        }
        bool mirrored = mode == MirrorMode::kFlip;
        if (mode == MirrorMode::kLeftToRight) {
            mirrored = side[i] < 0;
        } else if (mode == MirrorMode::kRightToLeft) {
            mirrored = side[i] > 0;
        }
        if (!mirrored) {
            continue;
        }
        const glm::mat3 r = m * rotationDegrees(model.joint(p).channels, model.jointAngles(p)) * m;
        const glm::vec3 a =
            nearestRotationDegrees(model.joint(j).channels, r, model.jointAngles(j));
        pose.angles[i] = glm::vec3(wrapDegrees(a.x), wrapDegrees(a.y), wrapDegrees(a.z));
    }
    out = std::move(pose);
    return true;
}

}  // namespace skel
