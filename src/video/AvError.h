// The one wording of a libav error code, for every message of src/video.
#pragma once

#include <string>

extern "C" {
#include <libavutil/error.h>
}

namespace skel::video {

// libav's text for `err` ("Invalid data found when processing input"), or
// "libav error N" when it has none.
inline std::string avErrorText(int err) {
    char buf[AV_ERROR_MAX_STRING_SIZE] = {};
    if (av_strerror(err, buf, sizeof buf) != 0) {
        return "libav error " + std::to_string(err);
    }
    return buf;
}

}  // namespace skel::video
