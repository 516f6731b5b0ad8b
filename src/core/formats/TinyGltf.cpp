// The one translation unit that compiles tinygltf (Debian's header-only
// libtinygltf-dev). Its image decoding is off (TINYGLTF_NO_STB_IMAGE and the
// rest, set for every includer by the skeleton_tinygltf CMake target): the
// reader installs a loader that keeps no pixels, since we draw no meshes.
#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>
