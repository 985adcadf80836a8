// Loads the OpenGL functions of the current context through the backend's proc-address query
// (OSMesaGetProcAddress, glfwGetProcAddress, eglGetProcAddress).
#pragma once

#include <glad/gl.h>

#include <string>

namespace aolab {

// Throws ContextError when loading fails or the context is older than OpenGL 4.5. Also routes
// high-severity GL debug messages to stderr.
void load_gl(GLADloadfunc get_proc_address);

// GL_RENDERER + " / " + GL_VERSION of the current context.
std::string current_renderer();

// For a backend that could not create a 4.5 core context: throws ContextError naming the version
// the current (fallback) context gives, read through `get_proc_address` without loading glad.
[[noreturn]] void throw_version_too_old(const std::string& backend, GLADloadfunc get_proc_address);

}  // namespace aolab
