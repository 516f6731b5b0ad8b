// libFuzzer target: the .limits parser for the built-in human, and an IK
// solve with what it accepts.
#include "FuzzChecks.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    skelfuzz::checkLimitsInput(data, size);
    return 0;
}
