#include "gl/context.hpp"
#include "gl/gl_loader.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <stdexcept>
#include <string>

namespace aolab {
namespace {

std::string last_glfw_error() {
  const char* description = nullptr;
  glfwGetError(&description);
  return description ? description : "unknown error";
}

struct GlfwLibrary {
  GlfwLibrary() {
    if (!glfwInit()) throw std::runtime_error("GLFW: cannot initialise: " + last_glfw_error());
  }
  ~GlfwLibrary() { glfwTerminate(); }
  GlfwLibrary(const GlfwLibrary&) = delete;
  GlfwLibrary& operator=(const GlfwLibrary&) = delete;
};

struct WindowDeleter {
  void operator()(GLFWwindow* window) const { glfwDestroyWindow(window); }
};

GLFWwindow* create_core_window(int width, int height) {
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, GLFW_TRUE);
  glfwWindowHint(GLFW_VISIBLE, GLFW_TRUE);
  GLFWwindow* window = glfwCreateWindow(width, height, "aolab", nullptr, nullptr);
  if (!window)
    throw std::runtime_error("GLFW: cannot create a window with an OpenGL 4.5 core context: " + last_glfw_error());
  return window;
}

class GlfwContext final : public GlContext {
 public:
  GlfwContext(int width, int height) : window_(create_core_window(width, height)) {
    make_current();
    load_gl(glfwGetProcAddress);
    renderer_ = current_renderer();
  }

  void make_current() override { glfwMakeContextCurrent(window_.get()); }

  // Polling here keeps the window responsive and should_close() current without an event loop.
  void swap_buffers() override {
    glfwSwapBuffers(window_.get());
    glfwPollEvents();
  }

  bool should_close() const override { return glfwWindowShouldClose(window_.get()); }

 private:
  GlfwLibrary library_;  // declared first: terminated after the window is destroyed
  std::unique_ptr<GLFWwindow, WindowDeleter> window_;
};

}  // namespace

std::unique_ptr<GlContext> create_glfw_context(int width, int height) {
  return std::make_unique<GlfwContext>(width, height);
}

}  // namespace aolab
