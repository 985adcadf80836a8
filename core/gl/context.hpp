// An OpenGL 4.5 core context with its functions loaded, from one of the backends below.
#pragma once

#include <memory>
#include <string>

namespace aolab {

enum class ContextKind {
  Headless,  // OSMesa, software rendering; nothing on screen
  Window,    // GLFW window
};

class GlContext {
 public:
  virtual ~GlContext() = default;
  virtual void make_current() = 0;
  virtual void swap_buffers() {}
  virtual bool should_close() const { return false; }
  // GL_RENDERER + " / " + GL_VERSION.
  const std::string& renderer() const { return renderer_; }

 protected:
  std::string renderer_;
};

// A headless context's default framebuffer is a tiny placeholder: render into framebuffer objects.
std::unique_ptr<GlContext> create_osmesa_context();
std::unique_ptr<GlContext> create_glfw_context(int width, int height);

// Creates the context, makes it current and loads the GL functions. Throws std::runtime_error
// when no OpenGL 4.5 core context can be had.
inline std::unique_ptr<GlContext> create_context(ContextKind kind, int width, int height) {
  if (kind == ContextKind::Window) return create_glfw_context(width, height);
  return create_osmesa_context();
}

}  // namespace aolab
