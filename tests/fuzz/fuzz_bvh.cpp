// libFuzzer target: the BVH reader, then a write and read back.
#include "FuzzChecks.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    skelfuzz::checkBvhInput(data, size);
    return 0;
}
