#include "gl/hardware.hpp"

#include <glad/gl.h>

#include <array>

namespace aolab {

bool is_hardware_renderer(std::string_view gl_renderer) {
  constexpr std::array<std::string_view, 4> kSoftware = {"llvmpipe", "softpipe", "Software Rasterizer", "SWR ("};
  if (gl_renderer.empty()) return false;
  for (std::string_view software : kSoftware)
    if (gl_renderer.find(software) != std::string_view::npos) return false;
  return true;
}

bool is_hardware_egl_device(std::string_view device_extensions) {
  return device_extensions.find("EGL_MESA_device_software") == std::string_view::npos;
}

bool current_renderer_is_hardware() {
  const GLubyte* renderer = glGetString(GL_RENDERER);
  return renderer && is_hardware_renderer(reinterpret_cast<const char*>(renderer));
}

}  // namespace aolab
