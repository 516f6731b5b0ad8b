#include "app/Screenshot.h"

#include <ctime>
#include <iostream>

#include "app/Terminal.h"

namespace skel::app {

void writeScreenshot(const std::string& dir, int number, const Image& image) {
    char stamp[32];
    const std::time_t now = std::time(nullptr);
    std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
    const std::string path = dir + "/skeleton-" + stamp + "-" + std::to_string(number) + ".png";
    Diagnostic diag;
    if (writePng(path, image, diag)) {
        say("screenshot: " + path + "\n");
    } else {
        std::cerr << diag.str() << '\n';
    }
}

}  // namespace skel::app
