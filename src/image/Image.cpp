#include "image/Image.h"

#include <cstdlib>
#include <memory>

#include "skeleton/Pose.h"
#include "skeleton/SkelFile.h"

// Debian's libstb builds the implementations into libstb.so.
#include <stb_image.h>
#include <stb_image_write.h>

namespace skel {

bool writePng(const std::string& path, const Image& image, Diagnostic& diag) {
    if (image.width <= 0 || image.height <= 0 ||
        image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4) {
        return fail(&diag, path, 0, "cannot write an empty or malformed image");
    }
    stbi_write_png_compression_level = kPngCompressionLevel;
    stbi_write_force_png_filter = kPngRowFilter;
    std::string png;
    const auto append = [](void* context, void* data, int size) {
        static_cast<std::string*>(context)->append(static_cast<const char*>(data),
                                                   static_cast<std::size_t>(size));
    };
    if (!stbi_write_png_to_func(append, &png, image.width, image.height, 4, image.rgba.data(),
                                image.width * 4)) {
        return fail(&diag, path, 0, "PNG encoding failed");
    }
    return writeFileAtomically(path, png, diag);
}

bool readPng(const std::string& path, Image& image, Diagnostic& diag) {
    std::string bytes;
    if (!readTextFile(path, std::size_t{256} << 20, bytes, diag)) {
        return false;
    }
    int w = 0, h = 0, channels = 0;
    std::unique_ptr<unsigned char, void (*)(void*)> data(
        stbi_load_from_memory(reinterpret_cast<const unsigned char*>(bytes.data()),
                              static_cast<int>(bytes.size()), &w, &h, &channels, 4),
        &stbi_image_free);
    if (!data) {
        return fail(&diag, path, 0, std::string("cannot decode image: ") + stbi_failure_reason());
    }
    image.width = w;
    image.height = h;
    image.rgba.assign(data.get(), data.get() + static_cast<std::size_t>(w) * h * 4);
    return true;
}

}  // namespace skel
