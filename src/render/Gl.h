// The one include for OpenGL in the render room: glad's 3.3 core loader.
#pragma once

#include <glad/gl.h>
