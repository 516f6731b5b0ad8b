// PNG files: what is written reads back exactly, opaque images as RGB and
// others with their alpha, and failures leave what was there.
#include "image/Image.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <random>

#include "TestUtil.h"

using skel::Image;

namespace {

// A random picture: flat runs (as a render's background), noise (as its
// edges) and, unless opaque, every alpha value.
Image randomImage(std::mt19937& rng, bool opaque) {
    Image image;
    image.width = 1 + static_cast<int>(rng() % 300);
    image.height = 1 + static_cast<int>(rng() % 200);
    image.rgba.resize(static_cast<std::size_t>(image.width) * image.height * 4);
    std::uint8_t run[4] = {242, 242, 242, 255};
    for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
        if (rng() % 16 == 0) {
            for (std::uint8_t& c : run) {
                c = static_cast<std::uint8_t>(rng());
            }
        }
        for (int c = 0; c < 4; ++c) {
            image.rgba[i + c] = rng() % 4 == 0 ? static_cast<std::uint8_t>(rng()) : run[c];
        }
        if (opaque) {
            image.rgba[i + 3] = 255;
        }
    }
    return image;
}

// The PNG colour type, from the IHDR chunk: 2 is RGB, 6 is RGBA.
int colourType(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    return bytes.size() > 25 ? static_cast<unsigned char>(bytes[25]) : -1;
}

}  // namespace

TEST(Png, WhatIsWrittenReadsBackExactly) {
    std::mt19937 rng(8);
    for (int n = 0; n < 40; ++n) {
        const bool opaque = n % 2 == 0;
        const Image image = randomImage(rng, opaque);
        const std::string path = skeltest::tmpPath("image.png");
        skel::Diagnostic d;
        ASSERT_TRUE(skel::writePng(path, image, d)) << d.str();
        EXPECT_EQ(colourType(path), opaque ? 2 : 6) << "opaque images are written as RGB";
        Image back;
        ASSERT_TRUE(skel::readPng(path, back, d)) << d.str();
        EXPECT_EQ(back.width, image.width);
        EXPECT_EQ(back.height, image.height);
        EXPECT_TRUE(back.rgba == image.rgba) << "image " << n;
    }
}

TEST(Png, OneTranslucentPixelKeepsTheAlpha) {
    std::mt19937 rng(9);
    for (const int alpha : {0, 1, 128, 254}) {
        Image image = randomImage(rng, true);
        const std::size_t pixel = rng() % (image.rgba.size() / 4);
        image.rgba[pixel * 4 + 3] = static_cast<std::uint8_t>(alpha);
        const std::string path = skeltest::tmpPath("translucent.png");
        skel::Diagnostic d;
        ASSERT_TRUE(skel::writePng(path, image, d)) << d.str();
        EXPECT_EQ(colourType(path), 6) << "alpha " << alpha;
        Image back;
        ASSERT_TRUE(skel::readPng(path, back, d)) << d.str();
        EXPECT_TRUE(back.rgba == image.rgba) << "alpha " << alpha;
    }
}

TEST(Png, AFailedWriteNamesThePathAndKeepsTheOldFile) {
    const std::string path = skeltest::writeTmp("old.png", "the old contents");
    Image empty;
    skel::Diagnostic d;
    EXPECT_FALSE(skel::writePng(path, empty, d));
    EXPECT_NE(d.str().find(path), std::string::npos) << d.str();
    std::ifstream in(path);
    EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "the old contents");

    Image one;
    one.width = one.height = 1;
    one.rgba = {1, 2, 3, 255};
    const std::string nowhere = skeltest::tmpPath("no/such/folder/x.png");
    EXPECT_FALSE(skel::writePng(nowhere, one, d));
    EXPECT_NE(d.str().find(nowhere), std::string::npos) << d.str();
}
