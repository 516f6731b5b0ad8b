// libFuzzer target: the glTF reader (.gltf text or .glb), then a model loaded
// from what it read.
#include "FuzzChecks.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    skelfuzz::checkGltfInput(data, size);
    return 0;
}
