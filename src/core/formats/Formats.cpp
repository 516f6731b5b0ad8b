#include "skeleton/formats/Formats.h"

#include <cctype>
#include <string>

#include "skeleton/formats/BvhFile.h"
#include "skeleton/formats/GltfFile.h"

namespace skel {

namespace {

// The lower-case extension of a path's last component, "" when none.
std::string extension(std::string_view path) {
    const std::size_t slash = path.rfind('/');
    const std::string_view base = slash == std::string_view::npos ? path : path.substr(slash + 1);
    const std::size_t dot = base.rfind('.');
    std::string ext;
    if (dot != std::string_view::npos && dot > 0) {
        for (const char c : base.substr(dot + 1)) {
            ext += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        }
    }
    return ext;
}

// The first non-blank line, quoted and cut at 40 characters, bytes that are
// not printable ASCII shown as '?'.
std::string firstLine(std::string_view head) {
    std::size_t start = 0;
    while (start < head.size() && std::isspace(static_cast<unsigned char>(head[start]))) {
        ++start;
    }
    std::string line;
    for (std::size_t i = start; i < head.size() && head[i] != '\n' && head[i] != '\r'; ++i) {
        if (line.size() == 40) {
            line += "...";
            break;
        }
        const unsigned char c = static_cast<unsigned char>(head[i]);
        line += c >= 0x20 && c < 0x7f ? static_cast<char>(c) : '?';
    }
    return "'" + line + "'";
}

bool blank(std::string_view head) {
    for (const char c : head) {
        if (!std::isspace(static_cast<unsigned char>(c))) {
            return false;
        }
    }
    return true;
}

}  // namespace

bool contentFitsNoFormat(std::string_view path, std::string_view head, std::string_view name,
                         Diagnostic& diag) {
    const std::string ext = extension(path);
    const bool bvh = ext == "bvh";
    if ((!bvh && ext != "gltf" && ext != "glb") || isBvhText(head) || isGltfText(head)) {
        return false;
    }
    const std::string file(name);
    if (blank(head)) {
        return fail(&diag, file, 0,
                    bvh ? "the file is empty: a BVH file starts with the word HIERARCHY"
                        : "the file is empty: a glTF file is a JSON object ({ ... }) or a GLB "
                          "starting with the magic 'glTF'") ||
               true;
    }
    return fail(&diag, file, 1,
                bvh ? "not a BVH file: its first line " + firstLine(head) +
                          " lacks the word HIERARCHY that a BVH file starts with"
                    : "not a glTF file: its first line " + firstLine(head) +
                          " starts neither a JSON object ('{') nor a GLB (the magic 'glTF')") ||
           true;
}

}  // namespace skel
