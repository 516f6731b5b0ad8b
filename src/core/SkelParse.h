// parseSkel's two ways of reading a line, for the tests that hold them to
// the same results (private to the core).
#pragma once

#include <string_view>

#include "skeleton/Diagnostic.h"
#include "skeleton/SkelFile.h"

namespace skel::detail {

// How pass 1 reads joint lines. kPlainLinesFast (what parseSkel does) reads
// plain "tx ty tz parent" lines in one pass and every other line through
// text::LineScanner; kScannerOnly reads all of them through the scanner.
// The results, messages included, must be the same.
enum class LineReading { kPlainLinesFast, kScannerOnly };

bool parseSkel(std::string_view text, std::string_view fileName, SkelData& out, Diagnostic& diag,
               LineReading reading);

}  // namespace skel::detail
