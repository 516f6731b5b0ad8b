#include "skeleton/Diagnostic.h"

#include <utility>

namespace skel {

std::string Diagnostic::str() const {
    std::string s = file;
    if (line > 0) {
        s += ':' + std::to_string(line);
    }
    return s + ": error: " + message;
}

bool fail(Diagnostic* diag, std::string file, int line, std::string message) {
    if (diag) {
        diag->file = std::move(file);
        diag->line = line;
        diag->message = std::move(message);
    }
    return false;
}

}  // namespace skel
