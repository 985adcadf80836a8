// EGL without a window system: a device of EGL_EXT_platform_device (a GPU on a headless server),
// else Mesa's surfaceless platform. The context has no surface; rendering goes to framebuffer objects.
#include "gl/context.hpp"
#include "gl/egl_devices.hpp"
#include "gl/gl_loader.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <algorithm>
#include <cstdlib>
#include <vector>

namespace aolab {
namespace {

bool has_extension(EGLDisplay display, std::string_view extension) {
  const char* extensions = eglQueryString(display, EGL_EXTENSIONS);
  return extensions && std::string_view(extensions).find(extension) != std::string_view::npos;
}

// Never terminated: an EGL display belongs to the whole process, and eglTerminate unloads Mesa's
// driver, leaving its remaining allocations in a library LeakSanitizer can no longer name.
class InitializedDisplay {
 public:
  explicit InitializedDisplay(EGLDisplay display) : display_(display) {
    if (display_ == EGL_NO_DISPLAY) throw_egl_failure("eglGetPlatformDisplay");
    if (!eglInitialize(display_, nullptr, nullptr)) throw_egl_failure("eglInitialize");
    if (!has_extension(display_, "EGL_KHR_surfaceless_context"))
      throw EglFailure("the display lacks EGL_KHR_surfaceless_context");
  }
  EGLDisplay get() const { return display_; }

 private:
  EGLDisplay display_;
};

EGLConfig any_opengl_config(EGLDisplay display) {
  if (has_extension(display, "EGL_KHR_no_config_context")) return EGL_NO_CONFIG_KHR;
  const EGLint attributes[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint count = 0;
  if (!eglChooseConfig(display, attributes, &config, 1, &count) || count == 0) throw_egl_failure("eglChooseConfig");
  return config;
}

EGLContext create_core_context(EGLDisplay display, EGLConfig config, EGLint major, EGLint minor) {
  const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION, major, EGL_CONTEXT_MINOR_VERSION, minor,
                               EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  return eglCreateContext(display, config, EGL_NO_CONTEXT, attributes);
}

void make_current(EGLDisplay display, EGLContext context) {
  if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) throw_egl_failure("eglMakeCurrent");
}

// Without 4.5 core, the newest core context the display gives says which version there is.
[[noreturn]] void throw_without_core_45(EGLDisplay display, EGLConfig config, const std::string& label) {
  const EGLint error = eglGetError();
  const EGLContext fallback = create_core_context(display, config, 3, 2);
  if (fallback == EGL_NO_CONTEXT || !eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, fallback))
    throw EglFailure("eglCreateContext (OpenGL 4.5 core): " + egl_error_name(error));
  try {
    throw_version_too_old("EGL " + label, eglGetProcAddress);
  } catch (...) {
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display, fallback);
    throw;
  }
}

EGLContext create_core_45_context(EGLDisplay display, const std::string& label) {
  if (!eglBindAPI(EGL_OPENGL_API)) throw_egl_failure("eglBindAPI(EGL_OPENGL_API)");
  const EGLConfig config = any_opengl_config(display);
  const EGLContext context = create_core_context(display, config, 4, 5);
  if (context == EGL_NO_CONTEXT) throw_without_core_45(display, config, label);
  return context;
}

class EglContext final : public GlContext {
 public:
  EglContext(EGLDisplay display, const std::string& label)
      : display_(display), context_(create_core_45_context(display_.get(), label)) {
    try {
      make_current();
      load_gl(eglGetProcAddress);
    } catch (...) {
      release();
      throw;
    }
    renderer_ = "egl " + label + ": " + current_renderer();
  }
  ~EglContext() override { release(); }

  void make_current() override { aolab::make_current(display_.get(), context_); }

 private:
  void release() {
    eglMakeCurrent(display_.get(), EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_.get(), context_);
  }

  InitializedDisplay display_;
  EGLContext context_;
};

std::unique_ptr<GlContext> context_on(const EglDevice& device) {
  return std::make_unique<EglContext>(eglGetPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, device.handle, nullptr),
                                      "device " + std::to_string(device.index));
}

std::unique_ptr<GlContext> surfaceless_context() {
  return std::make_unique<EglContext>(eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr),
                                      "surfaceless");
}

std::vector<EglDevice> devices_or_throw(const std::string& what) {
  try {
    return egl_devices();
  } catch (const EglFailure& failure) {
    throw ContextError("EGL: " + what + ": " + failure.what());
  }
}

std::unique_ptr<GlContext> context_on_or_throw(const EglDevice& device) {
  try {
    return context_on(device);
  } catch (const EglFailure& failure) {
    throw ContextError("EGL: device " + describe(device) + ": " + failure.what());
  }
}

std::unique_ptr<GlContext> context_on_device(int index) {
  const std::vector<EglDevice> devices = devices_or_throw("--device " + std::to_string(index));
  if (index < 0 || index >= static_cast<int>(devices.size()))
    throw ContextError("EGL: --device " + std::to_string(index) + " is not in the device list: " + device_list(devices));
  return context_on_or_throw(devices[static_cast<std::size_t>(index)]);
}

// The first hardware device of the list; nothing, with `why_not` said, when there is none.
std::optional<EglDevice> first_hardware_device(std::string& why_not) {
  std::vector<EglDevice> devices;
  try {
    devices = egl_devices();
  } catch (const EglFailure& failure) {
    why_not = std::string("device platform: ") + failure.what();
    return std::nullopt;
  }
  const auto hardware = std::find_if(devices.begin(), devices.end(), [](const EglDevice& d) { return d.hardware; });
  if (hardware != devices.end()) return *hardware;
  why_not = "device platform: " + (devices.empty() ? "no devices" : "no hardware device, only " + device_list(devices));
  return std::nullopt;
}

// The first hardware device's context; nothing, with `why_not` said, when there is none or it fails.
std::unique_ptr<GlContext> first_hardware_context(std::string& why_not) {
  const std::optional<EglDevice> hardware = first_hardware_device(why_not);
  if (!hardware) return nullptr;
  try {
    return context_on(*hardware);
  } catch (const EglFailure& failure) {
    why_not = "device " + describe(*hardware) + ": " + failure.what();
    return nullptr;
  }
}

// EGL_PLATFORM=surfaceless, which Mesa reads for its default display, skips the device platform.
bool surfaceless_asked() {
  const char* platform = std::getenv("EGL_PLATFORM");
  return platform && std::string_view(platform) == "surfaceless";
}

}  // namespace

std::unique_ptr<GlContext> create_egl_context(std::optional<int> device) {
  if (device) return context_on_device(*device);
  std::string device_failure = "device platform: skipped for EGL_PLATFORM=surfaceless";
  if (!surfaceless_asked())
    if (std::unique_ptr<GlContext> context = first_hardware_context(device_failure)) return context;
  try {
    return surfaceless_context();
  } catch (const EglFailure& failure) {
    throw ContextError("EGL: no device or platform works; tried " + device_failure + "; surfaceless platform: " +
                       failure.what());
  }
}

std::unique_ptr<GlContext> create_hardware_egl_context() {
  std::string none;
  const std::optional<EglDevice> hardware = first_hardware_device(none);
  return hardware ? context_on_or_throw(*hardware) : nullptr;
}

}  // namespace aolab
