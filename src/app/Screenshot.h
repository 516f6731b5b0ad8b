// Screenshot: the 's' key's PNG files, and reading the window's back buffer.
#pragma once

#include <string>

#include "app/Layout.h"
#include "image/Image.h"

namespace skel::app {

// Writes `image` as DIR/skeleton-YYYYmmdd-HHMMSS-N.png and says the path
// ("screenshot: PATH"), or says on stderr why it could not.
void writeScreenshot(const std::string& dir, int number, const Image& image);

// The pixels of `rect` in the current GL context's back buffer as the
// window shows them: RGBA8, rows top to bottom.
Image readBackBuffer(const PixelRect& rect);

}  // namespace skel::app
