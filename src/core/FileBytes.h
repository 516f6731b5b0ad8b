// Reading a whole file into memory for the loaders (private to the core).
//
// A std::string of the file's size is zeroed before the file is read into
// it: 28 MB for a 10^6-joint file, about 2 ms of its load. FileBytes holds
// the bytes in a buffer that is not, backed by huge pages when large
// (HugePages.h). readTextFile (SkelFile.h) is this, copied into a string.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>

#include "skeleton/Diagnostic.h"

namespace skel::detail {

class FileBytes {
  public:
    std::string_view view() const { return {m_data.get(), m_size}; }
    // Room for at least `bytes`, keeping what is held; never shrinks.
    void reserve(std::size_t bytes);
    char* end() { return m_data.get() + m_size; }
    std::size_t room() const { return m_capacity - m_size; }
    void grow(std::size_t bytes) { m_size += bytes; }  // After writing at end().

  private:
    std::unique_ptr<char[]> m_data;
    std::size_t m_size = 0;
    std::size_t m_capacity = 0;
};

// Reads a whole regular file of at most maxBytes. Rejects directories,
// missing, unreadable or oversized files with a message naming the path, and
// then leaves `out` unspecified.
bool readFileBytes(const std::string& path, std::size_t maxBytes, FileBytes& out, Diagnostic& diag);

}  // namespace skel::detail
