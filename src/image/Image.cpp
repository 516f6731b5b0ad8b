#include "image/Image.h"

#include <zlib.h>

#include <algorithm>
#include <cstdlib>
#include <memory>

#include "skeleton/formats/Files.h"
#include "skeleton/formats/Pose.h"
#include "skeleton/formats/SkelFile.h"

namespace {

// stb_image_write's hook for the deflate step (STBIW_ZLIB_COMPRESS): zlib's,
// at stb's compression level. Returns a malloc'd buffer (stb frees it), or
// null when zlib fails.
unsigned char* deflateWithZlib(unsigned char* data, int length, int* outLength, int level) {
    z_stream stream{};
    if (deflateInit(&stream, level) != Z_OK) {
        return nullptr;
    }
    const uLong bound = deflateBound(&stream, static_cast<uLong>(length));
    auto* out = static_cast<unsigned char*>(std::malloc(bound));
    stream.next_in = data;
    stream.avail_in = static_cast<uInt>(length);
    stream.next_out = out;
    stream.avail_out = static_cast<uInt>(bound);
    const bool ok = out && deflate(&stream, Z_FINISH) == Z_STREAM_END;
    *outLength = static_cast<int>(stream.total_out);
    deflateEnd(&stream);
    if (!ok) {
        std::free(out);
        return nullptr;
    }
    return out;
}

}  // namespace

// stb_image (reading) comes built in Debian's libstb.so. The writer is
// compiled here from Debian's header, so that it can use zlib's deflate; its
// functions are static to this file, apart from libstb.so's copies.
#include <stb_image.h>
#define STBIW_ZLIB_COMPRESS deflateWithZlib
#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image_write.h>

namespace skel {

bool writePng(const std::string& path, const Image& image, Diagnostic& diag) {
    if (image.width <= 0 || image.height <= 0 ||
        image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4) {
        return fail(&diag, path, 0, "cannot write an empty or malformed image");
    }
    stbi_write_png_compression_level = kPngCompressionLevel;
    stbi_write_force_png_filter = kPngRowFilter;
    // Opaque (every render is): three channels, a quarter less to compress.
    const std::size_t pixels = static_cast<std::size_t>(image.width) * image.height;
    bool opaque = true;
    for (std::size_t i = 0; i < pixels && opaque; ++i) {
        opaque = image.rgba[i * 4 + 3] == 255;
    }
    std::vector<std::uint8_t> rgb;
    if (opaque) {
        rgb.resize(pixels * 3);
        for (std::size_t i = 0; i < pixels; ++i) {
            std::copy_n(image.rgba.data() + i * 4, 3, rgb.data() + i * 3);
        }
    }
    const int channels = opaque ? 3 : 4;
    const std::uint8_t* data = opaque ? rgb.data() : image.rgba.data();
    std::string png;
    const auto append = [](void* context, void* bytes, int size) {
        static_cast<std::string*>(context)->append(static_cast<const char*>(bytes),
                                                   static_cast<std::size_t>(size));
    };
    if (!stbi_write_png_to_func(append, &png, image.width, image.height, channels, data,
                                image.width * channels)) {
        return fail(&diag, path, 0, "PNG encoding failed");
    }
    return writeFileAtomically(path, png, diag);
}

bool readPng(const std::string& path, Image& image, Diagnostic& diag) {
    std::string bytes;
    if (!readFile(path, std::size_t{256} << 20, bytes, diag)) {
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
