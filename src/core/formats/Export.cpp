#include "skeleton/formats/Export.h"

#include "skeleton/model/SkeletalModel.h"

namespace skel {

namespace {

// Joints in depth-first pre-order, children in file order.
void preOrder(const Joint* joint, std::vector<const Joint*>& out) {
    out.push_back(joint);
    for (const Joint* child : joint->children) {
        preOrder(child, out);
    }
}

ChannelList rootChannels() {
    ChannelList c;
    c.list = {Channel::kXposition, Channel::kYposition, Channel::kZposition,
              Channel::kZrotation, Channel::kYrotation, Channel::kXrotation};
    c.count = 6;
    return c;
}

}  // namespace

void exportRecords(const SkeletalModel& model, ExportMotion motion, SkelData& data, Clip& clip) {
    data = SkelData{};
    clip = Clip{};
    if (!model.rootJoint()) {
        return;
    }
    const bool bvh = model.format() == SkeletalModel::Format::kBvh;
    std::vector<const Joint*> order;
    order.reserve(model.jointCount());
    preOrder(model.rootJoint(), order);
    std::vector<int> position(model.jointCount());
    for (std::size_t k = 0; k < order.size(); ++k) {
        position[order[k]->index] = static_cast<int>(k);
    }
    for (const Joint* j : order) {
        const bool root = j == model.rootJoint();
        const int parent = model.parent(j->index);
        data.parents.push_back(root ? -1 : position[parent]);
        data.depths.push_back(model.depth(j->index));
        data.lines.push_back(0);
        data.names.push_back(j->name);
        data.endSites.push_back(j->endSite ? 1 : 0);
        data.channels.push_back(bvh ? j->channels : root ? rootChannels() : j->channels);
        data.offsets.push_back(!bvh && root ? glm::vec3(0.0f) : j->offset);
        clip.channelCount += data.channels.back().count;
    }
    data.root = 0;
    data.maxDepth = model.maxDepth();
    clip.frameTime = model.clip().empty() ? 1.0 / 30.0 : model.clip().frameTime;

    if (bvh && motion == ExportMotion::kAsLoaded) {
        // Each frame's values, joint by joint in the new order (for a model
        // read from a BVH file it is the file's, and the rows copy as read).
        const Clip& from = model.clip();
        clip.frameCount = from.frameCount;
        clip.values.reserve(from.values.size());
        for (int f = 0; f < from.frameCount; ++f) {
            for (const Joint* j : order) {
                const float* v = from.frame(f) + j->firstChannel;
                clip.values.insert(clip.values.end(), v, v + j->channels.count);
            }
        }
        return;
    }
    clip.frameCount = 1;
    clip.values.reserve(static_cast<std::size_t>(clip.channelCount));
    for (std::size_t k = 0; k < order.size(); ++k) {
        const Joint* j = order[k];
        const glm::vec3 translation(j->transform[3]);
        const glm::vec3 degrees = model.jointAngles(j->index);
        for (const Channel c : data.channels[k]) {
            clip.values.push_back(isRotation(c) ? degrees[channelAxis(c)]
                                                : translation[channelAxis(c)]);
        }
    }
}

}  // namespace skel
