// InputReader: an input read a chunk at a time by the rules of Files.h, for
// a loader that parses as it reads and stops at its first error without
// reading the rest (private to the core).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "skeleton/formats/Diagnostic.h"

namespace skel {

class InputReader {
  public:
    InputReader() = default;
    InputReader(const InputReader&) = delete;
    InputReader& operator=(const InputReader&) = delete;
    ~InputReader();

    // Opens `path` for at most maxBytes. On failure fills `diag`.
    bool open(const std::string& path, std::size_t maxBytes, Diagnostic& diag);

    // The next chunk (at most 64 KiB) into `chunk`, valid until the next
    // call; an empty chunk is the end of the input. On failure fills `diag`.
    bool read(std::string_view& chunk, Diagnostic& diag);

    // A regular file's size (0 for a stream): what the whole input will take.
    std::size_t sizeHint() const { return m_sizeHint; }

  private:
    int m_fd = -1;
    bool m_owned = false;
    std::string m_name;
    std::size_t m_maxBytes = 0;
    std::size_t m_sizeHint = 0;
    std::size_t m_bytes = 0;  // Read so far.
    std::string m_buffer;
};

}  // namespace skel
