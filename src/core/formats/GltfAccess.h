// GltfAccess: the part of the glTF reader that speaks tinygltf: loading a
// file's bytes into a tinygltf::Model, and reading an accessor's numbers with
// every bound checked. Private to the core (GltfFile.cpp uses it).
#pragma once

#include <tiny_gltf.h>

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace skel::gltf {

// `text` after an optional UTF-8 byte order mark and JSON blanks.
std::string_view skipBlanks(std::string_view text);

// True when the bytes start with the GLB magic "glTF".
bool isGlb(std::string_view bytes);

// The JSON text's limits (a .gltf file, or a GLB's JSON chunk): what
// tinygltf holds in memory grows with the JSON's elements, not its bytes, so
// the objects are bounded too ('{' counted anywhere, which errs on the safe
// side). Buffers in a GLB's binary chunk or .bin files count only against
// kMaxFileBytes.
inline constexpr std::size_t kMaxGltfJsonBytes = std::size_t{128} << 20;
inline constexpr std::size_t kMaxGltfObjects = 2'000'000;

// False, with `why`, when the JSON text exceeds the limits above.
bool checkJsonSize(std::string_view bytes, std::string& why);

// Loads a .glb (by its magic) or .gltf text, within the limits above. Buffers come from data URIs,
// the GLB chunk, or regular files under baseDir (read as Files.h reads inputs, within
// kMaxFileBytes); images are kept undecoded and external ones unread. On failure sets `why` to one
// sentence (tinygltf's messages, joined).
bool loadModel(std::string_view bytes, const std::string& baseDir, tinygltf::Model& model,
               std::string& why);

// Reads accessor `index` into `out`: `width` numbers an element (1 SCALAR,
// 3 VEC3, 4 VEC4), floats, or for a rotation also normalised integers mapped
// as the specification says (to the nearest float). Refuses, with `why` naming the accessor: a
// missing accessor, bufferView or buffer, the wrong type, a sparse or empty
// accessor, elements past the end of their bufferView or of its buffer, a
// non-finite value.
bool readAccessor(const tinygltf::Model& m, int index, int width, bool rotation,
                  std::vector<float>& out, std::string& why);

}  // namespace skel::gltf
