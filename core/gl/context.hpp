// An OpenGL 4.5 core context with its functions loaded, from one of the backends below.
#pragma once

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace aolab {

enum class Backend {
  Auto,    // EGL on a hardware device when there is one, else OSMesa
  Osmesa,  // software rendering (llvmpipe); nothing on screen
  Egl,     // EGL without a display: a GPU through EGL_EXT_platform_device, or Mesa's surfaceless platform
  Glfw,    // a window
};

struct ContextRequest {
  Backend backend = Backend::Auto;
  std::optional<int> egl_device;  // an index into the EGL device list; EGL's choice when empty
};

// No context of the kind asked for: no EGL device works, a device index beyond the list, or a
// context older than OpenGL 4.5 core. The message is one line naming what was tried.
struct ContextError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class GlContext {
 public:
  virtual ~GlContext() = default;
  virtual void make_current() = 0;
  virtual void swap_buffers() {}
  virtual bool should_close() const { return false; }
  // "<backend>: " + GL_RENDERER + " / " + GL_VERSION, e.g. "osmesa: llvmpipe (...) / 4.5 (Core Profile) Mesa 22.3.6".
  const std::string& renderer() const { return renderer_; }

 protected:
  std::string renderer_;
};

// "auto", "osmesa", "egl", "glfw"; and back, nothing for another name.
std::string_view backend_name(Backend backend);
std::optional<Backend> backend_named(std::string_view name);

// A headless context's default framebuffer is a tiny placeholder (or none): render into framebuffer
// objects. glad's function pointers are global, so a process renders through one backend.
std::unique_ptr<GlContext> create_osmesa_context();
std::unique_ptr<GlContext> create_glfw_context(int width, int height);
// `device` of the EGL device list; else the first hardware device, else Mesa's surfaceless platform.
std::unique_ptr<GlContext> create_egl_context(std::optional<int> device);
// The first hardware device of the EGL device list; nothing when there is none.
std::unique_ptr<GlContext> create_hardware_egl_context();

// Creates the context, makes it current and loads the GL functions. Throws ContextError when no
// OpenGL 4.5 core context can be had; `width` and `height` size a window.
std::unique_ptr<GlContext> create_context(const ContextRequest& request, int width, int height);

}  // namespace aolab
