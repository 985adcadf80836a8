#include "gl/glfw_context.hpp"
#include "gl/gl_loader.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <string>

namespace aolab {
namespace {

std::string last_glfw_error() {
  const char* description = nullptr;
  glfwGetError(&description);
  return description ? description : "unknown error";
}

GLFWwindow* create_core_window(int width, int height) {
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, GLFW_TRUE);
  glfwWindowHint(GLFW_VISIBLE, GLFW_TRUE);
  GLFWwindow* window = glfwCreateWindow(width, height, "aolab", nullptr, nullptr);
  if (!window)
    throw ContextError("GLFW: cannot create a window with an OpenGL 4.5 core context: " + last_glfw_error());
  return window;
}

}  // namespace

GlfwLibrary::GlfwLibrary() {
  if (!glfwInit()) throw ContextError("GLFW: cannot initialise: " + last_glfw_error());
}

GlfwLibrary::~GlfwLibrary() { glfwTerminate(); }

void GlfwContext::WindowDeleter::operator()(GLFWwindow* window) const { glfwDestroyWindow(window); }

GlfwContext::GlfwContext(int width, int height) : window_(create_core_window(width, height)) {
  make_current();
  load_gl(glfwGetProcAddress);
  renderer_ = "glfw: " + current_renderer();
}

void GlfwContext::make_current() { glfwMakeContextCurrent(window_.get()); }

void GlfwContext::swap_buffers() {
  glfwSwapBuffers(window_.get());
  glfwPollEvents();
}

bool GlfwContext::should_close() const { return glfwWindowShouldClose(window_.get()); }

std::unique_ptr<GlContext> create_glfw_context(int width, int height) {
  return std::make_unique<GlfwContext>(width, height);
}

}  // namespace aolab
