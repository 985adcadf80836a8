#include "gl/gl_loader.hpp"

#include "gl/context.hpp"

#include <iostream>

namespace aolab {
namespace {

void GLAD_API_PTR print_debug_message(GLenum /*source*/, GLenum /*type*/, GLuint /*id*/, GLenum /*severity*/,
                                      GLsizei /*length*/, const GLchar* message, const void* /*user*/) {
  std::cerr << "GL: " << message << '\n';
}

void report_high_severity_messages() {
  glEnable(GL_DEBUG_OUTPUT);
  glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_FALSE);
  glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DEBUG_SEVERITY_HIGH, 0, nullptr, GL_TRUE);
  // Compile errors reach the user through ShaderError, with the file names put back.
  glDebugMessageControl(GL_DEBUG_SOURCE_SHADER_COMPILER, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_FALSE);
  glDebugMessageCallback(print_debug_message, nullptr);
}

std::string gl_string(GLenum name) {
  const GLubyte* text = glGetString(name);
  return text ? reinterpret_cast<const char*>(text) : "";
}

}  // namespace

void load_gl(GLADloadfunc get_proc_address) {
  const int version = gladLoadGL(get_proc_address);
  if (version == 0) throw ContextError("cannot load the OpenGL functions");
  const int major = GLAD_VERSION_MAJOR(version);
  const int minor = GLAD_VERSION_MINOR(version);
  if (major < 4 || (major == 4 && minor < 5))
    throw ContextError("OpenGL 4.5 core required, the context has " + std::to_string(major) + "." +
                             std::to_string(minor) + " (" + gl_string(GL_RENDERER) + ")");
  report_high_severity_messages();
}

std::string current_renderer() { return gl_string(GL_RENDERER) + " / " + gl_string(GL_VERSION); }

void throw_version_too_old(const std::string& backend, GLADloadfunc get_proc_address) {
  using GetString = const GLubyte*(GLAD_API_PTR*)(GLenum);
  const auto get_string = reinterpret_cast<GetString>(get_proc_address("glGetString"));
  const auto text = [&](GLenum name) {
    const GLubyte* value = get_string ? get_string(name) : nullptr;
    return value ? std::string(reinterpret_cast<const char*>(value)) : std::string("unknown");
  };
  throw ContextError(backend + ": no OpenGL 4.5 core context; the context it gives is OpenGL " + text(GL_VERSION) +
                     " (" + text(GL_RENDERER) + ")");
}

}  // namespace aolab
