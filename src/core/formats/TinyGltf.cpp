// tinygltf's implementation (Debian's libtinygltf-dev ships it as one header):
// the one translation unit that defines TINYGLTF_IMPLEMENTATION. The target
// skeleton_tinygltf (src/core/CMakeLists.txt) defines TINYGLTF_NO_STB_IMAGE
// and TINYGLTF_NO_STB_IMAGE_WRITE for every unit that includes the header,
// as its inline code needs: no images are decoded or encoded.
#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>
