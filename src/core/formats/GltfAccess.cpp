#include "formats/GltfAccess.h"

#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "skeleton/formats/Diagnostic.h"
#include "skeleton/formats/Files.h"
#include "skeleton/formats/SkelData.h"

namespace skel::gltf {

// ---- Telling the format, and tinygltf's side.

std::string_view skipBlanks(std::string_view text) {
    if (text.substr(0, 3) == "\xEF\xBB\xBF") {
        text.remove_prefix(3);
    }
    while (!text.empty() &&
           (text[0] == ' ' || text[0] == '\t' || text[0] == '\n' || text[0] == '\r')) {
        text.remove_prefix(1);
    }
    return text;
}

namespace {

// tinygltf's reads of buffers beside the file: regular files only, within
// the input limit, through the project's reader.
bool fileExists(const std::string& path, void*) {
    struct stat st {};
    return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

std::string expandPath(const std::string& path, void*) {
    return path;  // No ~ or variables: a URI names a file as it is.
}

bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                   void*) {
    std::string bytes;
    Diagnostic diag;
    if (!readFile(path, kMaxFileBytes, bytes, diag)) {
        if (err) {
            *err += diag.message + "\n";
        }
        return false;
    }
    out->assign(bytes.begin(), bytes.end());
    return true;
}

bool writeNothing(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
    if (err) {
        *err += "the reader writes no files\n";
    }
    return false;
}

// Images are kept undecoded: we draw no meshes.
bool skipImage(tinygltf::Image*, const int, std::string*, std::string*, int, int,
               const unsigned char*, int, void*) {
    return true;
}

// tinygltf's error text as one sentence: its lines joined by "; ".
std::string oneLine(const std::string& text) {
    std::string out;
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t end = text.find('\n', start);
        end = end == std::string::npos ? text.size() : end;
        std::string line = text.substr(start, end - start);
        while (!line.empty() && (line.back() == ' ' || line.back() == '\r')) {
            line.pop_back();
        }
        if (!line.empty()) {
            out += (out.empty() ? "" : "; ") + line;
        }
        start = end + 1;
    }
    return out.empty() ? std::string("tinygltf could not read it") : out;
}

}  // namespace

bool isGlb(std::string_view bytes) {
    return bytes.substr(0, 4) == "glTF";
}

namespace {

// The JSON text of a file: a GLB's first chunk (when its header says so), or
// the whole text.
std::string_view jsonOf(std::string_view bytes) {
    if (!isGlb(bytes) || bytes.size() < 20) {
        return bytes;
    }
    std::uint32_t length = 0;
    std::memcpy(&length, bytes.data() + 12, 4);
    return bytes.substr(20, length);
}

}  // namespace

bool checkJsonSize(std::string_view bytes, std::string& why) {
    const std::string_view json = jsonOf(bytes);
    if (json.size() > kMaxGltfJsonBytes) {
        why = "its JSON is " + counted(json.size(), "byte") + ", more than the limit of " +
              counted(kMaxGltfJsonBytes, "byte") +
              " (keep the buffers in .bin files or the GLB's binary chunk)";
        return false;
    }
    const std::size_t objects = static_cast<std::size_t>(std::count(json.begin(), json.end(), '{'));
    if (objects > kMaxGltfObjects) {
        why = "its JSON has " + counted(objects, "object") + ", more than the limit of " +
              std::to_string(kMaxGltfObjects);
        return false;
    }
    return true;
}

bool loadModel(std::string_view bytes, const std::string& baseDir, tinygltf::Model& model,
               std::string& why) {
    if (!checkJsonSize(bytes, why)) {
        return false;
    }
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(skipImage, nullptr);
    loader.SetFsCallbacks({fileExists, expandPath, readWholeFile, writeNothing, nullptr});
    std::string err;
    std::string warn;
    const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
    const auto size = static_cast<unsigned int>(bytes.size());
    bool ok = false;
    if (isGlb(bytes)) {
        ok = loader.LoadBinaryFromMemory(&model, &err, &warn, data, size, baseDir);
    } else {
        const std::string_view json = skipBlanks(bytes);
        ok = loader.LoadASCIIFromString(&model, &err, &warn, json.data(),
                                        static_cast<unsigned int>(json.size()), baseDir);
    }
    if (!ok) {
        // tinygltf names the file, not what needed it; images are never read.
        const bool missing = err.find("File not found") != std::string::npos;
        why = (missing ? "a buffer's file is missing: " : "not read as glTF: ") + oneLine(err);
    }
    return ok;
}

// ---- Accessors.

namespace {

int componentsOf(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR:
            return 1;
        case TINYGLTF_TYPE_VEC3:
            return 3;
        case TINYGLTF_TYPE_VEC4:
            return 4;
        default:
            return 0;
    }
}

// One component as the accessor stores it; normalised integers as the
// specification maps them to [-1, 1] or [0, 1].
float component(const unsigned char* p, int type) {
    switch (type) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT: {
            float f;
            std::memcpy(&f, p, 4);
            return f;
        }
        case TINYGLTF_COMPONENT_TYPE_BYTE:
            return static_cast<float>(std::max(static_cast<std::int8_t>(*p) / 127.0, -1.0));
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return static_cast<float>(*p / 255.0);
        case TINYGLTF_COMPONENT_TYPE_SHORT: {
            std::int16_t s;
            std::memcpy(&s, p, 2);
            return static_cast<float>(std::max(s / 32767.0, -1.0));
        }
        default: {
            std::uint16_t u;
            std::memcpy(&u, p, 2);
            return static_cast<float>(u / 65535.0);
        }
    }
}

// Checks where accessor `a` lies; sets `at` to its first byte and `stride`.
bool locate(const tinygltf::Model& m, const tinygltf::Accessor& a, std::size_t elementSize,
            const unsigned char*& at, std::size_t& stride, std::string& why) {
    const int v = a.bufferView;
    if (v < 0 || static_cast<std::size_t>(v) >= m.bufferViews.size()) {
        why = "its bufferView " + std::to_string(v) + " does not exist";
        return false;
    }
    const tinygltf::BufferView& view = m.bufferViews[static_cast<std::size_t>(v)];
    if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= m.buffers.size()) {
        why = "bufferView " + std::to_string(v) + "'s buffer " + std::to_string(view.buffer) +
              " does not exist";
        return false;
    }
    const std::vector<unsigned char>& data = m.buffers[static_cast<std::size_t>(view.buffer)].data;
    if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset) {
        why = "bufferView " + std::to_string(v) + " runs past the end of buffer " +
              std::to_string(view.buffer) + " (" + counted(data.size(), "byte") + ")";
        return false;
    }
    stride = view.byteStride ? view.byteStride : elementSize;
    const std::size_t avail = view.byteLength;
    if (stride < elementSize) {
        why = "bufferView " + std::to_string(v) + "'s byteStride " + std::to_string(stride) +
              " is less than an element (" + counted(elementSize, "byte") + ")";
        return false;
    }
    if (a.byteOffset > avail || avail - a.byteOffset < elementSize ||
        a.count > (avail - a.byteOffset - elementSize) / stride + 1) {
        why = "its " + counted(a.count, "element") + " run past the end of bufferView " +
              std::to_string(v) + " (" + counted(avail, "byte") + ")";
        return false;
    }
    at = data.data() + view.byteOffset + a.byteOffset;
    return true;
}

}  // namespace

bool readAccessor(const tinygltf::Model& m, int index, int width, bool rotation,
                  std::vector<float>& out, std::string& why) {
    const std::string label = "accessor " + std::to_string(index);
    if (index < 0 || static_cast<std::size_t>(index) >= m.accessors.size()) {
        why = label + " does not exist";
        return false;
    }
    const tinygltf::Accessor& a = m.accessors[static_cast<std::size_t>(index)];
    const int type = a.componentType;
    const bool integer =
        type == TINYGLTF_COMPONENT_TYPE_BYTE || type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
        type == TINYGLTF_COMPONENT_TYPE_SHORT || type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
    if (componentsOf(a.type) != width ||
        !(type == TINYGLTF_COMPONENT_TYPE_FLOAT || (rotation && integer && a.normalized))) {
        why = label + " holds the wrong kind of value: expected " +
              (width == 1 ? std::string("SCALAR") : "VEC" + std::to_string(width)) + " floats" +
              (rotation ? " (or normalised integers)" : "");
        return false;
    }
    if (a.sparse.isSparse) {
        why = label + " is sparse, which the reader does not read in animations";
        return false;
    }
    if (a.count == 0) {
        why = label + " has no elements";
        return false;
    }
    const std::size_t size = static_cast<std::size_t>(
        tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(type)));
    const std::size_t elementSize = size * static_cast<std::size_t>(width);
    const unsigned char* at = nullptr;
    std::size_t stride = 0;
    if (!locate(m, a, elementSize, at, stride, why)) {
        why = label + ": " + why;
        return false;
    }
    out.clear();  // Filled in one pass: no zeroing first.
    out.reserve(a.count * static_cast<std::size_t>(width));
    for (std::size_t e = 0; e < a.count; ++e) {
        for (int c = 0; c < width; ++c) {
            const float value =
                component(at + e * stride + static_cast<std::size_t>(c) * size, type);
            if (!std::isfinite(value)) {
                why = label + " holds a non-finite value (element " + std::to_string(e) + ")";
                return false;
            }
            out.push_back(value);
        }
    }
    return true;
}

}  // namespace skel::gltf
