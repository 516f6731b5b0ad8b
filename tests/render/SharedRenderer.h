// One headless renderer per test program, made on first use: creating an
// OSMesa context and compiling shaders once keeps the render tests fast.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "headless/OffscreenRender.h"

namespace skeltest {

inline skel::headless::OffscreenRenderer& sharedRenderer() {
    static skel::headless::OffscreenRenderer* renderer = [] {
        auto* r = new skel::headless::OffscreenRenderer;
        std::string error;
        if (!r->init(&error)) {
            ADD_FAILURE() << "cannot set up headless rendering: " << error;
        }
        return r;
    }();
    return *renderer;
}

}  // namespace skeltest
