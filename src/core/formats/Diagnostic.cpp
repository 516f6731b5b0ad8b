#include "skeleton/formats/Diagnostic.h"

#include <utility>

namespace skel {

std::string Diagnostic::str() const {
    std::string s = file;
    if (line > 0) {
        s += ':' + std::to_string(line);
        if (column > 0) {
            s += ':' + std::to_string(column);
        }
    }
    return s + ": error: " + message;
}

bool fail(Diagnostic* diag, std::string file, int line, std::string message) {
    return fail(diag, std::move(file), line, 0, std::move(message));
}

bool fail(Diagnostic* diag, std::string file, int line, int column, std::string message) {
    if (diag) {
        diag->file = std::move(file);
        diag->line = line;
        diag->column = column;
        diag->message = std::move(message);
    }
    return false;
}

std::string counted(std::size_t n, std::string_view noun, std::string_view plural) {
    std::string s = std::to_string(n) + ' ';
    if (n == 1) {
        return s.append(noun);
    }
    return plural.empty() ? s.append(noun).append("s") : s.append(plural);
}

}  // namespace skel
