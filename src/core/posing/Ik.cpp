#include "skeleton/posing/Ik.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <limits>
#include <string>

#include "skeleton/model/SkeletalModel.h"

namespace skel {

namespace {

bool validJoint(const SkeletalModel& model, int joint) {
    return joint >= 0 && static_cast<std::size_t>(joint) < model.jointCount();
}

std::size_t childCount(const SkeletalModel& model, int joint) {
    return model.joint(joint).children.size();
}

// The least rotation taking direction `from` to direction `to` (neither
// zero); about a perpendicular axis when they are opposite.
glm::mat3 turnBetween(const glm::vec3& from, const glm::vec3& to) {
    const glm::vec3 u = glm::normalize(from);
    const glm::vec3 v = glm::normalize(to);
    const float c = glm::dot(u, v);
    glm::vec3 k = glm::cross(u, v);
    if (c < -1.0f + 1e-6f) {
        // A half turn about any axis perpendicular to u.
        glm::vec3 p = std::abs(u.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
        p = glm::normalize(glm::cross(u, p));
        return 2.0f * glm::outerProduct(p, p) - glm::mat3(1.0f);
    }
    // Rodrigues with k = u x v: R = I + [k] + [k]^2 / (1 + c).
    const glm::mat3 kx(0, k.z, -k.y, -k.z, 0, k.x, k.y, -k.x, 0);
    return glm::mat3(1.0f) + kx + (kx * kx) * (1.0f / (1.0f + c));
}

// The rotation by |w| radians about w.
glm::mat3 rotationAbout(const glm::vec3& w) {
    const float t = glm::length(w);
    if (t <= 0.0f) {
        return glm::mat3(1.0f);
    }
    const glm::vec3 k = w / t;
    const glm::mat3 kx(0, k.z, -k.y, -k.z, 0, k.x, k.y, -k.x, 0);
    return glm::mat3(1.0f) + std::sin(t) * kx + (1.0f - std::cos(t)) * (kx * kx);
}

// The chain's joints' world rotations and positions from the current angles:
// pos[k] and rot[k] of chain[k]; the root's parent frame is fixed.
struct ChainState {
    std::vector<glm::vec3> angles;       // Channel values, by chain position.
    std::vector<glm::vec3> translation;  // Local translations (rest + position channels).
    std::vector<glm::mat3> rot;
    std::vector<glm::vec3> pos;
    glm::mat3 baseRot{1.0f};  // The chain root's parent's world rotation.
    const JointLimits* limits = nullptr;

    // Chain joint k's angles, as its limits allow.
    glm::vec3 limited(const std::vector<int>& chain, std::size_t k, const glm::vec3& a) const {
        return limits ? limits->clamp(chain[k], a) : a;
    }

    // Recomputes from chain position `from` down.
    void forward(const SkeletalModel& model, const std::vector<int>& chain, std::size_t from) {
        for (std::size_t k = from; k < chain.size(); ++k) {
            const glm::mat3 parentRot = k == 0 ? baseRot : rot[k - 1];
            if (k > 0) {
                pos[k] = pos[k - 1] + rot[k - 1] * translation[k];
            }
            rot[k] = parentRot * rotationDegrees(model.joint(chain[k]).channels, angles[k]);
        }
    }
};

}  // namespace

std::vector<int> ikChain(const SkeletalModel& model, int joint, int bones) {
    if (!validJoint(model, joint) || joint == model.rootIndex()) {
        return {};
    }
    bones = std::clamp(bones, 1, model.depth(joint));
    std::vector<int> chain;
    for (int j = joint, k = 0; k <= bones; ++k, j = model.parent(j)) {
        chain.push_back(j);
    }
    std::reverse(chain.begin(), chain.end());
    return chain;
}

bool isGirdle(const SkeletalModel& model, int joint) {
    if (!validJoint(model, joint) || joint == model.rootIndex() ||
        childCount(model, model.parent(joint)) < 2 || childCount(model, joint) != 1) {
        return false;
    }
    const Joint& child = *model.joint(joint).children[0];
    if (child.children.size() != 1) {
        return false;
    }
    const float bone = glm::length(child.offset);
    const float next = glm::length(child.children[0]->offset);
    return bone < kGirdleRatio * next;
}

std::vector<int> defaultIkChain(const SkeletalModel& model, int joint) {
    if (!validJoint(model, joint) || joint == model.rootIndex()) {
        return {};
    }
    int bones = 1;
    for (int top = model.parent(joint); top != model.rootIndex(); top = model.parent(top)) {
        const int up = model.parent(top);
        if (childCount(model, up) != 1 || isGirdle(model, up)) {
            break;
        }
        ++bones;
    }
    return ikChain(model, joint, bones);
}

namespace {

// The chain and target solveIk takes: a path from parent to child of at
// least two joints of the model, a finite target and tolerance.
bool validateIk(const SkeletalModel& model, const std::vector<int>& chain, const glm::vec3& target,
                float tolerance, Diagnostic* diag) {
    const std::string file = model.sourceName();
    if (chain.size() < 2) {
        return fail(diag, file, 0,
                    "IK chain needs at least two joints, has " + std::to_string(chain.size()));
    }
    for (std::size_t k = 0; k < chain.size(); ++k) {
        if (!validJoint(model, chain[k])) {
            return fail(
                diag, file, 0,
                "IK chain joint " + std::to_string(chain[k]) + " is not a joint of the model");
        }
        if (k > 0 && model.parent(chain[k]) != chain[k - 1]) {
            return fail(diag, file, 0,
                        "IK chain is not a path: joint " + std::to_string(chain[k]) +
                            "'s parent is not joint " + std::to_string(chain[k - 1]));
        }
    }
    if (!std::isfinite(target.x) || !std::isfinite(target.y) || !std::isfinite(target.z)) {
        return fail(diag, file, 0, "IK target is not finite");
    }
    if (!std::isfinite(tolerance) || tolerance < 0.0f) {
        return fail(diag, file, 0, "IK tolerance must be finite and not negative");
    }
    return true;
}

// One FABRIK pass over the points q (q[0] stays), the segments between them
// `length` long: straight at an unreachable target, else from the target back
// to the base and out again.
void fabrikPass(std::vector<glm::vec3>& q, const std::vector<float>& length,
                const glm::vec3& target) {
    const std::size_t points = q.size();
    const glm::vec3 base = q[0];
    float reach = 0.0f;
    for (const float l : length) {
        reach += l;
    }
    const auto step = [](const glm::vec3& from, const glm::vec3& toward, const glm::vec3& fallback,
                         float l) {
        const glm::vec3 d = toward - from;
        const float dl = glm::length(d);
        return from + (dl > 0.0f ? d / dl : fallback) * l;
    };
    if (glm::length(target - base) >= reach) {
        const glm::vec3 dir = glm::normalize(target - base);
        for (std::size_t p = 0; p + 1 < points; ++p) {
            q[p + 1] = q[p] + dir * length[p];
        }
        return;
    }
    const std::vector<glm::vec3> old = q;
    q[points - 1] = target;
    for (std::size_t p = points - 1; p-- > 0;) {
        const glm::vec3 was = glm::normalize(old[p] - old[p + 1]);
        q[p] = step(q[p + 1], q[p], was, length[p]);
    }
    q[0] = base;
    for (std::size_t p = 0; p + 1 < points; ++p) {
        const glm::vec3 was = glm::normalize(old[p + 1] - old[p]);
        q[p + 1] = step(q[p], q[p + 1], was, length[p]);
    }
}

// One damped least-squares step (the Jacobian of the end's
// position in every turned joint's world rotation): FABRIK alone
// crawls when the target is near the chain's full reach (a nearly
// straight knee); this step's linearisation bends it at once.
// Kept only when it brings the end nearer.
void dampedStep(ChainState& s, const SkeletalModel& model, const std::vector<int>& chain,
                const std::vector<std::size_t>& turned, const glm::vec3& target) {
    const std::size_t n = chain.size();
    const glm::vec3 e = target - s.pos[n - 1];
    glm::mat3 a(0.0f);
    for (const std::size_t k : turned) {
        const glm::vec3 r = s.pos[n - 1] - s.pos[k];
        a += glm::dot(r, r) * glm::mat3(1.0f) - glm::outerProduct(r, r);
    }
    const float damping = glm::dot(e, e) + 1e-6f * (a[0][0] + a[1][1] + a[2][2]);
    const std::vector<glm::vec3> before = s.angles;
    const float errorBefore = glm::length(e);
    const glm::vec3 y = glm::inverse(a + damping * glm::mat3(1.0f)) * e;
    std::vector<glm::mat3> deltas;
    for (const std::size_t k : turned) {
        const glm::vec3 w = glm::cross(s.pos[n - 1] - s.pos[k], y);
        const glm::mat3 parentRot = k == 0 ? s.baseRot : s.rot[k - 1];
        deltas.push_back(glm::transpose(parentRot) * rotationAbout(w) * parentRot);
    }
    for (std::size_t p = 0; p < turned.size(); ++p) {
        const std::size_t k = turned[p];
        const glm::mat3 local =
            deltas[p] * rotationDegrees(model.joint(chain[k]).channels, s.angles[k]);
        s.angles[k] = s.limited(
            chain, k, nearestRotationDegrees(model.joint(chain[k]).channels, local, s.angles[k]));
    }
    s.forward(model, chain, turned[0]);
    if (!(glm::length(s.pos[n - 1] - target) < errorBefore)) {
        s.angles = before;  // The linearisation overshot: keep FABRIK's pass.
        s.forward(model, chain, turned[0]);
    }
}

// The chain's state in the model's current pose, or with the chain's angles
// of `from`.
ChainState chainState(const SkeletalModel& model, const std::vector<int>& chain, const Pose* from) {
    const std::size_t n = chain.size();
    ChainState s;
    s.angles.resize(n);
    s.translation.resize(n);
    s.rot.resize(n);
    s.pos.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
        s.angles[k] = from ? from->angles[chain[k]] : model.jointAngles(chain[k]);
        s.translation[k] = glm::vec3(model.joint(chain[k]).transform[3]);
    }
    const int rootParent = model.parent(chain[0]);
    if (rootParent >= 0) {
        s.baseRot = glm::mat3(model.jointMatList[rootParent]);
    }
    s.pos[0] = glm::vec3(model.jointMatList[chain[0]][3]);
    s.forward(model, chain, 0);
    return s;
}

// The chain positions turned: the joints above the end with rotation
// channels, below every chain joint that branches (turning a joint above one
// that branches would move the other branch). The joints between two of
// them are carried rigidly.
std::vector<std::size_t> turnedJoints(const SkeletalModel& model, const std::vector<int>& chain) {
    const std::size_t n = chain.size();
    std::size_t first = 0;
    for (std::size_t k = 0; k + 1 < n; ++k) {
        if (model.joint(chain[k]).children.size() > 1) {
            first = k + 1;
        }
    }
    std::vector<std::size_t> turned;
    for (std::size_t k = first; k + 1 < n; ++k) {
        if (model.joint(chain[k]).channels.hasRotation()) {
            turned.push_back(k);
        }
    }
    return turned;
}

// FABRIK's points: the turned joints, then the end (chain positions).
struct Points {
    const std::vector<std::size_t>& turned;
    std::size_t end;
    std::size_t size() const { return turned.size() + 1; }
    std::size_t operator[](std::size_t p) const { return p < turned.size() ? turned[p] : end; }
};

// Turns chain joint k by `delta` (world), as its own channels can.
void turnJoint(ChainState& s, const SkeletalModel& model, const std::vector<int>& chain,
               std::size_t k, const glm::mat3& delta) {
    const glm::mat3 parentRot = k == 0 ? s.baseRot : s.rot[k - 1];
    const glm::mat3 local = glm::transpose(parentRot) * delta * s.rot[k];
    s.angles[k] = s.limited(
        chain, k, nearestRotationDegrees(model.joint(chain[k]).channels, local, s.angles[k]));
    s.forward(model, chain, k);
}

// `middle` swung about the line from `a` to `b` into the half-plane `pole`
// points to (its distances to both kept); as it is when the pole, or its
// distance from the line, is zero, or the pole lies along the line.
glm::vec3 swungToPole(const glm::vec3& a, const glm::vec3& middle, const glm::vec3& b,
                      const glm::vec3& pole) {
    const glm::vec3 line = b - a;
    const float l = glm::length(line);
    if (!(l > 0.0f)) {
        return middle;
    }
    const glm::vec3 axis = line / l;
    const glm::vec3 v = middle - a;
    const glm::vec3 along = axis * glm::dot(v, axis);
    const float off = glm::length(v - along);
    const glm::vec3 side = pole - axis * glm::dot(pole, axis);
    const float sl = glm::length(side);
    if (!(off > 0.0f) || !(sl > 1e-6f * glm::length(pole))) {
        return middle;
    }
    return a + along + side * (off / sl);
}

// Turns a two-bone limb's first joint about the line from it to the end (so
// the end stays where it is) until the middle lies in the pole's half-plane.
void swivelToPole(ChainState& s, const SkeletalModel& model, const std::vector<int>& chain,
                  const std::vector<std::size_t>& turned, const glm::vec3& pole) {
    const std::size_t first = turned[0], end = chain.size() - 1;
    const glm::vec3 a = s.pos[first], middle = s.pos[turned[1]], b = s.pos[end];
    const glm::vec3 want = swungToPole(a, middle, b, pole);
    if (!(glm::length(b - a) > 0.0f) || want == middle) {
        return;
    }
    const glm::vec3 axis = glm::normalize(b - a);
    const glm::vec3 from = middle - a - axis * glm::dot(middle - a, axis);
    const glm::vec3 to = want - a - axis * glm::dot(want - a, axis);
    const float angle = std::atan2(glm::dot(glm::cross(from, to), axis), glm::dot(from, to));
    turnJoint(s, model, chain, first, rotationAbout(axis * angle));
}

// One solver pass: FABRIK places the points, a two-bone limb's middle is
// swung to the pole, each turned joint, parents
// first, points at its next point from where it really is now, then one
// damped least-squares step.
void solverPass(ChainState& s, const SkeletalModel& model, const std::vector<int>& chain,
                const Points& points, const std::vector<float>& length, const glm::vec3& target,
                const glm::vec3& pole, std::vector<glm::vec3>& q) {
    for (std::size_t p = 0; p < points.size(); ++p) {
        q[p] = s.pos[points[p]];
    }
    fabrikPass(q, length, target);
    if (q.size() == 3) {
        q[1] = swungToPole(q[0], q[1], q[2], pole);
    }
    for (std::size_t p = 0; p + 1 < points.size(); ++p) {
        const std::size_t k = points.turned[p];
        const glm::vec3 now = s.pos[points[p + 1]] - s.pos[k];
        const glm::vec3 want = q[p + 1] - s.pos[k];
        if (glm::length(now) <= 0.0f || glm::length(want) <= 0.0f) {
            continue;
        }
        turnJoint(s, model, chain, k, turnBetween(now, want));
    }
    dampedStep(s, model, chain, points.turned, target);
}

// The options solveIk takes besides the chain and target (validateIk has
// checked those).
bool validateOptions(const SkeletalModel& model, const IkOptions& o, Diagnostic* diag) {
    const std::string file = model.sourceName();
    if (o.from) {
        if (o.from->angles.size() != model.jointCount()) {
            return fail(diag, file, 0,
                        "IK start pose has " + counted(o.from->angles.size(), "joint") +
                            ", the skeleton " + counted(model.jointCount(), "joint"));
        }
        for (const glm::vec3& a : o.from->angles) {
            if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(a.z)) {
                return fail(diag, file, 0, "IK start pose has an angle that is not finite");
            }
        }
    }
    if (!std::isfinite(o.pole.x) || !std::isfinite(o.pole.y) || !std::isfinite(o.pole.z)) {
        return fail(diag, file, 0, "IK pole is not finite");
    }
    if (o.limits && !o.limits->empty() &&
        (o.limits->min.size() != model.jointCount() ||
         o.limits->max.size() != model.jointCount())) {
        return fail(diag, file, 0, "IK limits are for another skeleton");
    }
    return true;
}

}  // namespace

bool solveIk(const SkeletalModel& model, const std::vector<int>& chain, const glm::vec3& target,
             float tolerance, IkResult& out, Diagnostic* diag) {
    IkOptions options;
    options.tolerance = tolerance;
    return solveIk(model, chain, target, options, out, diag);
}

bool solveIk(const SkeletalModel& model, const std::vector<int>& chain, const glm::vec3& target,
             const IkOptions& options, IkResult& out, Diagnostic* diag) {
    const float tolerance = options.tolerance;
    if (!validateIk(model, chain, target, tolerance, diag) ||
        !validateOptions(model, options, diag)) {
        return false;
    }
    const std::size_t n = chain.size();
    ChainState s = chainState(model, chain, options.from);
    const std::vector<std::size_t> turned = turnedJoints(model, chain);
    if (options.limits && !options.limits->empty()) {
        s.limits = options.limits;
        for (const std::size_t k : turned) {
            s.angles[k] = s.limited(chain, k, s.angles[k]);
        }
        s.forward(model, chain, 0);
    }
    const Points points{turned, n - 1};
    std::vector<float> length(points.size() - 1);
    for (std::size_t p = 0; p + 1 < points.size(); ++p) {
        length[p] = glm::length(s.pos[points[p + 1]] - s.pos[points[p]]);
    }

    std::vector<glm::vec3> best = s.angles;
    float bestError = glm::length(s.pos[n - 1] - target);
    int iterations = 0;
    std::vector<glm::vec3> q(points.size());
    while (!turned.empty() && bestError > tolerance && iterations < kMaxIkIterations) {
        solverPass(s, model, chain, points, length, target, options.pole, q);
        ++iterations;
        const float error = glm::length(s.pos[n - 1] - target);
        if (!(error < bestError - tolerance * 1e-3f)) {
            if (error < bestError) {
                best = s.angles;
                bestError = error;
            }
            break;  // No longer nearer: straight at an unreachable target, or stuck.
        }
        best = s.angles;
        bestError = error;
    }

    if (turned.size() == 2 && glm::length(options.pole) > 0.0f) {
        s.angles = best;
        s.forward(model, chain, 0);
        swivelToPole(s, model, chain, turned, options.pole);
        best = s.angles;
        bestError = glm::length(s.pos[n - 1] - target);
    }

    IkResult result;
    result.pose = model.pose();
    for (std::size_t k = 0; k + 1 < n; ++k) {
        result.pose.angles[chain[k]] = best[k];
    }
    result.reached = bestError <= tolerance;
    result.iterations = iterations;
    result.error = bestError;
    out = std::move(result);
    return true;
}

namespace {

// The three points a two-bone limb's solve moves (the two turned joints and
// the end), world units; false for another chain.
bool limbPoints(const SkeletalModel& model, const std::vector<int>& chain, glm::vec3 (&p)[3]) {
    if (chain.size() < 2 || !validJoint(model, chain.back())) {
        return false;
    }
    for (const int j : chain) {
        if (!validJoint(model, j)) {
            return false;
        }
    }
    const std::vector<std::size_t> turned = turnedJoints(model, chain);
    if (turned.size() != 2) {
        return false;
    }
    p[0] = glm::vec3(model.jointMatList[chain[turned[0]]][3]);
    p[1] = glm::vec3(model.jointMatList[chain[turned[1]]][3]);
    p[2] = glm::vec3(model.jointMatList[chain.back()][3]);
    return true;
}

}  // namespace

glm::vec3 ikBendDirection(const SkeletalModel& model, const std::vector<int>& chain) {
    glm::vec3 p[3];
    if (!limbPoints(model, chain, p)) {
        return glm::vec3(0.0f);
    }
    const glm::vec3 line = p[2] - p[0];
    const float l = glm::length(line);
    if (!(l > 0.0f)) {
        return glm::vec3(0.0f);
    }
    const glm::vec3 axis = line / l;
    const glm::vec3 v = p[1] - p[0];
    const glm::vec3 off = v - axis * glm::dot(v, axis);
    const float ol = glm::length(off);
    // Straight within a thousandth of the limb: no side to keep.
    return ol > 1e-3f * l ? off / ol : glm::vec3(0.0f);
}

IkDragStart beginIkDrag(const SkeletalModel& model, const std::vector<int>& chain,
                        const IkDragStart* previous) {
    const Pose now = model.pose();
    if (previous && previous->chain == chain && previous->last == now &&
        previous->from.angles.size() == now.angles.size()) {
        return *previous;
    }
    IkDragStart start;
    start.chain = chain;
    start.from = now;
    start.pole = ikBendDirection(model, chain);
    start.last = now;
    return start;
}

glm::vec3 turnIkPole(const SkeletalModel& model, const std::vector<int>& chain,
                     const glm::vec3& pole, float radians) {
    glm::vec3 p[3];
    if (!limbPoints(model, chain, p) || !(glm::length(p[2] - p[0]) > 0.0f)) {
        return pole;
    }
    return rotationAbout(glm::normalize(p[2] - p[0]) * radians) * pole;
}

}  // namespace skel
