// Files: reading an input whole, and writing an output so that a failure
// never leaves a half-written file.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "skeleton/Diagnostic.h"

namespace skel {

// Reads a whole regular file of at most maxBytes. Rejects directories,
// missing, unreadable or oversized files with a message naming the path.
bool readTextFile(const std::string& path, std::size_t maxBytes, std::string& out,
                  Diagnostic& diag);

// Writes `contents` to a temporary file beside `path`, then renames it over
// `path`: a failure leaves any old file as it was.
bool writeFileAtomically(const std::string& path, std::string_view contents, Diagnostic& diag);

}  // namespace skel
