// Loads the OpenGL functions of the current context through the backend's proc-address query
// (OSMesaGetProcAddress, glfwGetProcAddress, eglGetProcAddress).
#pragma once

#include <glad/gl.h>

#include <string>

namespace aolab {

// Throws std::runtime_error when loading fails or the context is older than OpenGL 4.5. Also routes
// high-severity GL debug messages to stderr.
void load_gl(GLADloadfunc get_proc_address);

// GL_RENDERER + " / " + GL_VERSION of the current context.
std::string current_renderer();

}  // namespace aolab
