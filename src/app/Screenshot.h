// Screenshot: the 's' key's PNG files.
#pragma once

#include <string>

#include "app/Layout.h"
#include "image/Image.h"

namespace skel::app {

// Writes `image` as DIR/skeleton-YYYYmmdd-HHMMSS-N.png and says the path
// ("screenshot: PATH"), or says on stderr why it could not.
void writeScreenshot(const std::string& dir, int number, const Image& image);

}  // namespace skel::app
