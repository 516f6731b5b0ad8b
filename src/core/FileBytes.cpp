#include "FileBytes.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "HugePages.h"

namespace skel::detail {

void FileBytes::reserve(std::size_t bytes) {
    if (bytes <= m_capacity) {
        return;
    }
    // Whole huge pages when large; `new char[]` leaves the bytes unset.
    const std::size_t capacity = hugePageCapacity(bytes);
    std::unique_ptr<char[]> fresh(new char[capacity]);
    adviseHugePages(fresh.get(), capacity);
    std::copy_n(m_data.get(), m_size, fresh.get());
    m_data = std::move(fresh);
    m_capacity = capacity;
}

bool readFileBytes(const std::string& path, std::size_t maxBytes, FileBytes& out,
                   Diagnostic& diag) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::file_status st = fs::status(path, ec);
    if (ec || !fs::exists(st)) {
        return fail(&diag, path, 0, "cannot open file: no such file");
    }
    if (fs::is_directory(st)) {
        return fail(&diag, path, 0, "cannot read: it is a directory, not a file");
    }
    if (!fs::is_regular_file(st)) {
        return fail(&diag, path, 0, "cannot read: not a regular file");
    }
    const auto size = fs::file_size(path, ec);
    if (!ec && size > maxBytes) {
        return fail(&diag, path, 0,
                    "file is " + std::to_string(size) + " bytes, over the limit of " +
                        std::to_string(maxBytes));
    }
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
    if (!f) {
        return fail(&diag, path, 0, std::string("cannot open file: ") + std::strerror(errno));
    }
    FileBytes bytes;
    // The size measured, and one byte more: a read that fills it all has
    // met the end of the file only if the next one gets nothing.
    bytes.reserve((ec ? 0 : static_cast<std::size_t>(size)) + 1);
    for (;;) {
        if (bytes.room() == 0) {
            // The file has grown since it was measured: read on, within the limit.
            bytes.reserve(bytes.view().size() +
                          std::max<std::size_t>(bytes.view().size(), 1 << 16));
        }
        const std::size_t got = std::fread(bytes.end(), 1, bytes.room(), f.get());
        bytes.grow(got);
        if (bytes.view().size() > maxBytes) {
            return fail(&diag, path, 0,
                        "file is over the limit of " + std::to_string(maxBytes) + " bytes");
        }
        if (got == 0) {
            break;
        }
    }
    if (std::ferror(f.get())) {
        return fail(&diag, path, 0, std::string("cannot read file: ") + std::strerror(errno));
    }
    out = std::move(bytes);
    return true;
}

}  // namespace skel::detail
