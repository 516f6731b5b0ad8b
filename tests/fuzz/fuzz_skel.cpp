// libFuzzer target: the .skel loader, then transforms and a pose round trip.
#include "FuzzChecks.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    skelfuzz::checkSkelInput(data, size);
    return 0;
}
