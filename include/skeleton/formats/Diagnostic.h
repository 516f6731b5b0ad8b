// Diagnostic: what went wrong, and where, when an input is rejected.
//
// Every loader in the core reports failure through one of these instead of
// printing, so a front end decides how to show it. The text form follows the
// compiler convention `FILE:LINE:COL: error: WHAT` (`FILE:LINE: error: WHAT` when
// no column helps, `FILE: error: WHAT` when no single line is at fault), which editors and
// terminals can jump to.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace skel {

struct Diagnostic {
    std::string file;     // The name the caller gave for the input.
    int line = 0;         // 1-based line at fault; 0 when the input as a whole is.
    std::string message;  // What is wrong, in one sentence, without the prefix.
    int column = 0;       // 1-based column at fault; 0 when none is named.

    // "file:line:column: error: message", leaving out a column or line of 0.
    std::string str() const;
};

// Fills *diag (when non-null) and returns false, so callers can write
// `return fail(diag, file, line, "...")`.
bool fail(Diagnostic* diag, std::string file, int line, std::string message);
bool fail(Diagnostic* diag, std::string file, int line, int column, std::string message);

// "1 joint", "3 joints": n and the noun, plural when n != 1 (`plural` when
// given, the noun plus "s" otherwise). The one plural rule of every message.
std::string counted(std::size_t n, std::string_view noun, std::string_view plural = {});

}  // namespace skel
