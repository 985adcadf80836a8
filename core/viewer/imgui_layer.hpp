// Dear ImGui on a GLFW window with the OpenGL 3 renderer: set up once, one frame at a time.
#pragma once

struct GLFWwindow;

namespace aolab {

class ImGuiLayer {
 public:
  explicit ImGuiLayer(GLFWwindow* window);
  ~ImGuiLayer();
  ImGuiLayer(const ImGuiLayer&) = delete;
  ImGuiLayer& operator=(const ImGuiLayer&) = delete;

  void begin_frame();
  // Draws what the frame built into the current framebuffer.
  void end_frame();
};

}  // namespace aolab
