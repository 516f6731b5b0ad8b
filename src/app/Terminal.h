// Terminal: what the viewer says on standard output, and the assignment's
// question for a skeleton file at start (before the terminal's reader
// thread starts: it reads byte by byte, so nothing past its line is taken).
#pragma once

#include <string>

namespace skel::app {

class Session;

// `text` on standard output, flushed.
void say(const std::string& text);

// Opens the built-in 13-joint human figure.
bool openBuiltin(Session& session);

// Asks for a file on the terminal until one opens. An empty answer, end of
// input or no terminal opens the built-in figure; a file that fails prints
// why (stderr) and asks again.
bool askForSkeleton(Session& session);

}  // namespace skel::app
