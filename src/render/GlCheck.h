// GL error reporting. In debug builds checkGl() drains glGetError and prints
// each error with the place it was noticed; in release builds it is free.
#pragma once

namespace skel::render {

#ifndef NDEBUG
void checkGl(const char* where);
#else
inline void checkGl(const char*) {}
#endif

}  // namespace skel::render
