// Writing glTF files in tests with tinygltf's own writer: a model is built
// node by node and accessor by accessor (one buffer, floats), then written as
// .gltf text (the buffer as a data URI, or a .bin beside it) or as .glb.
#pragma once

#include <tiny_gltf.h>

#include <cstring>
#include <sstream>
#include <string>
#include <vector>

namespace skeltest {

class GltfBuilder {
  public:
    GltfBuilder() {
        model.asset.version = "2.0";
        model.buffers.emplace_back();
        model.scenes.emplace_back();
        model.defaultScene = 0;
    }

    // An accessor of floats, `width` a value (1, 3, 4 or 16), in a view of its own.
    int floats(const std::vector<float>& values, int width) {
        std::vector<unsigned char>& data = model.buffers[0].data;
        tinygltf::BufferView view;
        view.buffer = 0;
        view.byteOffset = data.size();
        view.byteLength = values.size() * sizeof(float);
        data.resize(data.size() + view.byteLength);
        std::memcpy(data.data() + view.byteOffset, values.data(), view.byteLength);
        while (data.size() % 4) {
            data.push_back(0);
        }
        model.bufferViews.push_back(view);
        tinygltf::Accessor a;
        a.bufferView = static_cast<int>(model.bufferViews.size()) - 1;
        a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
        a.count = values.size() / static_cast<std::size_t>(width);
        a.type = width == 1   ? TINYGLTF_TYPE_SCALAR
                 : width == 3 ? TINYGLTF_TYPE_VEC3
                 : width == 4 ? TINYGLTF_TYPE_VEC4
                              : TINYGLTF_TYPE_MAT4;
        model.accessors.push_back(a);
        return static_cast<int>(model.accessors.size()) - 1;
    }

    // A node with a name and a translation; `parent` -1 makes it a scene root.
    int node(const std::string& name, std::vector<double> translation, int parent = -1) {
        tinygltf::Node n;
        n.name = name;
        n.translation = std::move(translation);
        model.nodes.push_back(n);
        const int index = static_cast<int>(model.nodes.size()) - 1;
        if (parent >= 0) {
            model.nodes[static_cast<std::size_t>(parent)].children.push_back(index);
        } else {
            model.scenes[0].nodes.push_back(index);
        }
        return index;
    }

    tinygltf::Node& at(int node) { return model.nodes[static_cast<std::size_t>(node)]; }

    int skin(const std::vector<int>& joints, const std::string& name = "") {
        tinygltf::Skin s;
        s.joints = joints;
        s.name = name;
        model.skins.push_back(s);
        return static_cast<int>(model.skins.size()) - 1;
    }

    int animation(const std::string& name) {
        tinygltf::Animation a;
        a.name = name;
        model.animations.push_back(a);
        return static_cast<int>(model.animations.size()) - 1;
    }

    // A channel of animation `anim` moving `node`'s `path` with a sampler of
    // its own.
    void channel(int anim, int node, const std::string& path, const std::string& interpolation,
                 const std::vector<float>& times, const std::vector<float>& values) {
        tinygltf::Animation& a = model.animations[static_cast<std::size_t>(anim)];
        tinygltf::AnimationSampler s;
        s.input = floats(times, 1);
        s.output = floats(values, path == "rotation" ? 4 : 3);
        s.interpolation = interpolation;
        a.samplers.push_back(s);
        tinygltf::AnimationChannel c;
        c.sampler = static_cast<int>(a.samplers.size()) - 1;
        c.target_node = node;
        c.target_path = path;
        a.channels.push_back(c);
    }

    // The file as .gltf text (buffer as a data URI) or .glb bytes.
    std::string write(bool binary = false) {
        model.buffers[0].uri.clear();
        tinygltf::TinyGLTF writer;
        std::ostringstream out;
        writer.WriteGltfSceneToStream(&written(), out, false, binary);
        return out.str();
    }

    // The file as .gltf text at `path` with its buffer in `binName` beside it.
    bool writeWithBin(const std::string& path, const std::string& binName) {
        model.buffers[0].uri = binName;
        tinygltf::TinyGLTF writer;
        return writer.WriteGltfSceneToFile(&written(), path, false, false, true, false);
    }

    // The model as written: without its buffer while that is empty (a
    // buffer of no bytes is no glTF).
    const tinygltf::Model& written() {
        m_written = model;
        if (m_written.buffers[0].data.empty()) {
            m_written.buffers.clear();
        }
        return m_written;
    }

    tinygltf::Model model;

  private:
    tinygltf::Model m_written;
};

}  // namespace skeltest
