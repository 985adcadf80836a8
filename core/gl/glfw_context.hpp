// A GLFW window with an OpenGL 4.5 core context: the window the viewer draws into and reads
// input from.
#pragma once

#include "gl/context.hpp"

#include <memory>

struct GLFWwindow;

namespace aolab {

struct GlfwLibrary {
  GlfwLibrary();
  ~GlfwLibrary();
  GlfwLibrary(const GlfwLibrary&) = delete;
  GlfwLibrary& operator=(const GlfwLibrary&) = delete;
};

class GlfwContext final : public GlContext {
 public:
  GlfwContext(int width, int height);

  void make_current() override;
  // Polling here keeps the window responsive and should_close() current without an event loop.
  void swap_buffers() override;
  bool should_close() const override;
  GLFWwindow* window() const { return window_.get(); }

 private:
  struct WindowDeleter {
    void operator()(GLFWwindow* window) const;
  };

  GlfwLibrary library_;  // declared first: terminated after the window is destroyed
  std::unique_ptr<GLFWwindow, WindowDeleter> window_;
};

}  // namespace aolab
