// libFuzzer target: the .pose parser applied to the built-in human.
#include "FuzzChecks.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    skelfuzz::checkPoseInput(data, size);
    return 0;
}
