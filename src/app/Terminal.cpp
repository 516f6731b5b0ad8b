#include "app/Terminal.h"

#include <unistd.h>

#include <cstdio>
#include <iostream>

#include "app/Session.h"
#include "skeleton/formats/DefaultSkeleton.h"

namespace skel::app {

namespace {

// One line from standard input, read byte by byte so that nothing past the
// newline is buffered away from the terminal thread that reads on later.
// Returns false at end of input.
bool readRawLine(std::string& line) {
    line.clear();
    char c;
    ssize_t n;
    while ((n = ::read(STDIN_FILENO, &c, 1)) == 1) {
        if (c == '\n') {
            return true;
        }
        if (line.size() < 4096) {
            line += c;
        }
    }
    return !line.empty();
}

std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t\r");
    const auto e = s.find_last_not_of(" \t\r");
    return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

}  // namespace

void say(const std::string& text) {
    std::fputs(text.c_str(), stdout);
    std::fflush(stdout);
}

bool openBuiltin(Session& session) {
    return session.openSkeletonText(defaultSkeletonText(), kDefaultSkeletonName);
}

bool askForSkeleton(Session& session) {
    if (!::isatty(STDIN_FILENO)) {
        say("No terminal to ask for a file: showing the built-in human figure.\n");
        return openBuiltin(session);
    }
    for (;;) {
        say("Please enter filename.skel: ");
        std::string answer;
        if (!readRawLine(answer) || trim(answer).empty()) {
            say("Showing the built-in human figure.\n");
            return openBuiltin(session);
        }
        if (session.openSkeleton(trim(answer))) {
            return true;
        }
        std::cerr << session.message() << '\n';
    }
}

}  // namespace skel::app
