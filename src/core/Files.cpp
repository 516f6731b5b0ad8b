#include "skeleton/Files.h"

#include <unistd.h>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <system_error>

namespace skel {

bool readTextFile(const std::string& path, std::size_t maxBytes, std::string& out,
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
    std::string text;
    char buf[1 << 16];
    text.reserve(ec ? 0 : static_cast<std::size_t>(size));
    while (const std::size_t got = std::fread(buf, 1, sizeof buf, f.get())) {
        if (text.size() + got > maxBytes) {  // The file grew since it was measured.
            return fail(&diag, path, 0,
                        "file is over the limit of " + std::to_string(maxBytes) + " bytes");
        }
        text.append(buf, got);
    }
    if (std::ferror(f.get())) {
        return fail(&diag, path, 0, std::string("cannot read file: ") + std::strerror(errno));
    }
    out = std::move(text);
    return true;
}

bool writeFileAtomically(const std::string& path, std::string_view contents, Diagnostic& diag) {
    const std::string tmp = path + ".tmp" + std::to_string(::getpid());
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) {
        return fail(&diag, path, 0, std::string("cannot write: ") + std::strerror(errno));
    }
    const bool wrote = std::fwrite(contents.data(), 1, contents.size(), f) == contents.size();
    const int writeErrno = errno;
    const bool closed = std::fclose(f) == 0;
    if (!wrote || !closed) {
        std::remove(tmp.c_str());
        return fail(&diag, path, 0,
                    std::string("cannot write: ") + std::strerror(wrote ? errno : writeErrno));
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        const int e = errno;
        std::remove(tmp.c_str());
        return fail(&diag, path, 0, std::string("cannot replace file: ") + std::strerror(e));
    }
    return true;
}

}  // namespace skel
