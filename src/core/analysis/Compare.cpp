#include "skeleton/analysis/Compare.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/quaternion.hpp>
#include <numeric>

#include "skeleton/model/JointNames.h"
#include "skeleton/model/SkeletalModel.h"

namespace skel {

namespace {

JointNames namesOf(const SkeletalModel& m) {
    std::vector<std::string_view> names;
    for (std::size_t j = 0; j < m.jointCount(); ++j) {
        names.push_back(m.jointName(static_cast<int>(j)));
    }
    return JointNames(std::move(names));
}

// The first joint whose parent differs, or whose count does, or -1.
int firstShapeDifference(const SkeletalModel& a, const SkeletalModel& b) {
    const int n = static_cast<int>(std::min(a.jointCount(), b.jointCount()));
    for (int j = 0; j < n; ++j) {
        if (a.parent(j) != b.parent(j)) {
            return j;
        }
    }
    return a.jointCount() == b.jointCount() ? -1 : n;
}

std::string describe(const SkeletalModel& m, int j) {
    if (j >= static_cast<int>(m.jointCount())) {
        return m.sourceName() + " has only " + counted(m.jointCount(), "joint");
    }
    const int p = m.parent(j);
    return m.sourceName() + "'s joint " + std::to_string(j) + " '" + m.jointName(j) + "' " +
           (p < 0 ? std::string("is the root") : "has parent '" + m.jointName(p) + "'");
}

}  // namespace

bool matchJoints(const SkeletalModel& a, const SkeletalModel& b, const std::vector<int>& joints,
                 JointMatch& out, std::string* error) {
    out = JointMatch{};
    out.a = joints;
    if (out.a.empty()) {
        out.a.resize(a.jointCount());
        std::iota(out.a.begin(), out.a.end(), 0);
    }
    const JointNames inB = namesOf(b);
    int unnamed = -1;  // The first joint of A without exactly one namesake in B.
    for (const int j : out.a) {
        const NameMatch m = inB.find(a.jointName(j));
        if (!m.unique()) {
            unnamed = j;
            break;
        }
        out.b.push_back(m.first);
    }
    if (unnamed < 0) {
        return true;
    }
    const int shape = firstShapeDifference(a, b);
    if (shape < 0) {
        out.byName = false;
        out.b = out.a;
        return true;
    }
    if (error) {
        const NameMatch m = inB.find(a.jointName(unnamed));
        *error = "cannot match the skeletons: " + a.sourceName() + "'s joint " +
                 std::to_string(unnamed) + " '" + a.jointName(unnamed) + "' has " +
                 (m.found() ? "several joints of its name" : "no joint of its name") + " in " +
                 b.sourceName() + ", and the shapes differ at joint " + std::to_string(shape) +
                 " (" + describe(a, shape) + ", " + describe(b, shape) + ")";
    }
    return false;
}

namespace {

// The angle of R_A^T R_B in degrees, from the quaternion (accurate near 0).
double angleBetween(const glm::mat4& a, const glm::mat4& b) {
    if (glm::mat3(a) == glm::mat3(b)) {
        return 0.0;  // Exactly, not the rounding of R^T R.
    }
    const glm::dmat3 ra{glm::mat3(a)};
    const glm::dmat3 rb{glm::mat3(b)};
    const glm::dquat q = glm::quat_cast(glm::transpose(ra) * rb);
    const double s = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
    return glm::degrees(2.0 * std::atan2(s, std::abs(q.w)));
}

// The frames of A compared (Compare.h).
int framesCompared(const SkeletalModel& a, const SkeletalModel& b) {
    const Clip& ca = a.clip();
    const Clip& cb = b.clip();
    if (ca.empty()) {
        return 1;
    }
    if (cb.frameCount <= 1) {
        return ca.frameCount;
    }
    // Within B's span, allowing for the rounding of f * frame time.
    const double last = cb.duration() * (1.0 + 1e-9);
    int n = 1;
    while (n < ca.frameCount && n * ca.frameTime <= last) {
        ++n;
    }
    return n;
}

// B at A's time t: on its own frame when t is within a millionth of a frame
// of one (so that equal rates compare frame with frame, exactly), else
// interpolated.
void sampleAt(SkeletalModel& b, double t) {
    const Clip& clip = b.clip();
    if (clip.empty()) {
        return;
    }
    const double u = t / clip.frameTime;
    const double nearest = std::round(u);
    if (std::abs(u - nearest) < 1e-6 && nearest < clip.frameCount) {
        b.setFrame(static_cast<int>(nearest));
    } else {
        b.setTime(t);
    }
}

glm::dvec3 originOf(const SkeletalModel& m, Align align, const glm::dvec3& first) {
    if (align == Align::kRoot) {
        return glm::dvec3(m.jointMatList[static_cast<std::size_t>(m.rootIndex())][3]);
    }
    return align == Align::kFirst ? first : glm::dvec3(0.0);
}

}  // namespace

Comparison compareClips(SkeletalModel& a, SkeletalModel& b, const JointMatch& match, Align align) {
    Comparison out;
    out.frames = framesCompared(a, b);
    out.frameTime = a.clip().frameTime;
    out.joints.resize(match.a.size());
    glm::dvec3 firstA(0.0), firstB(0.0);
    for (int f = 0; f < out.frames; ++f) {
        if (!a.clip().empty()) {
            a.setFrame(f);
        }
        sampleAt(b, f * a.clip().frameTime);
        if (f == 0) {
            firstA = glm::dvec3(a.jointMatList[static_cast<std::size_t>(a.rootIndex())][3]);
            firstB = glm::dvec3(b.jointMatList[static_cast<std::size_t>(b.rootIndex())][3]);
        }
        const glm::dvec3 oa = originOf(a, align, firstA);
        const glm::dvec3 ob = originOf(b, align, firstB);
        // The positions' float resolution this frame: a difference below it
        // is the FK's rounding, not the clips' (docs/compare.md).
        float largest = 0.0f;
        for (std::size_t k = 0; k < match.a.size(); ++k) {
            const glm::vec4& pa = a.jointMatList[static_cast<std::size_t>(match.a[k])][3];
            const glm::vec4& pb = b.jointMatList[static_cast<std::size_t>(match.b[k])][3];
            for (int c = 0; c < 3; ++c) {
                largest = std::max({largest, std::abs(pa[c]), std::abs(pb[c])});
            }
        }
        const double resolution = kPositionResolution * largest;
        for (std::size_t k = 0; k < match.a.size(); ++k) {
            const glm::mat4& ma = a.jointMatList[static_cast<std::size_t>(match.a[k])];
            const glm::mat4& mb = b.jointMatList[static_cast<std::size_t>(match.b[k])];
            double d = glm::length((glm::dvec3(ma[3]) - oa) - (glm::dvec3(mb[3]) - ob));
            d = d < resolution ? 0.0 : d;
            JointDifference& j = out.joints[k];
            j.meanDistance += d;
            if (d > j.maxDistance) {
                j.maxDistance = d;
                j.maxFrame = f;
            }
            j.meanRotationDeg += angleBetween(ma, mb);
        }
    }
    for (std::size_t k = 0; k < out.joints.size(); ++k) {
        JointDifference& j = out.joints[k];
        j.joint = match.a[k];
        j.jointB = match.b[k];
        j.meanDistance /= out.frames;
        j.meanRotationDeg /= out.frames;
        out.mpjpe += j.meanDistance / static_cast<double>(out.joints.size());
        out.meanRotationDeg += j.meanRotationDeg / static_cast<double>(out.joints.size());
        if (j.maxDistance > out.joints[out.worst].maxDistance) {
            out.worst = k;
        }
    }
    return out;
}

}  // namespace skel
