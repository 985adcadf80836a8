#include "gl/context.hpp"

#include <array>
#include <iostream>
#include <utility>

namespace aolab {
namespace {

constexpr std::array<std::pair<Backend, std::string_view>, 4> kBackendNames = {{
    {Backend::Auto, "auto"}, {Backend::Osmesa, "osmesa"}, {Backend::Egl, "egl"}, {Backend::Glfw, "glfw"}}};

// A hardware device whose context fails leaves the software renderer, said once on stderr.
std::unique_ptr<GlContext> create_auto_context() {
  try {
    if (std::unique_ptr<GlContext> gpu = create_hardware_egl_context()) return gpu;
  } catch (const ContextError& error) {
    std::cerr << "aolab: warning: " << error.what() << "; rendering with OSMesa\n";
  }
  return create_osmesa_context();
}

}  // namespace

std::string_view backend_name(Backend backend) {
  for (const auto& [kind, name] : kBackendNames)
    if (kind == backend) return name;
  return "?";
}

std::optional<Backend> backend_named(std::string_view name) {
  for (const auto& [kind, known] : kBackendNames)
    if (known == name) return kind;
  return std::nullopt;
}

std::unique_ptr<GlContext> create_context(const ContextRequest& request, int width, int height) {
  if (request.egl_device && request.backend != Backend::Egl && request.backend != Backend::Auto)
    throw ContextError("--device picks an EGL device: it goes with --backend egl, not " +
                       std::string(backend_name(request.backend)));
  switch (request.backend) {
    case Backend::Osmesa: return create_osmesa_context();
    case Backend::Egl: return create_egl_context(request.egl_device);
    case Backend::Glfw: return create_glfw_context(width, height);
    case Backend::Auto: break;
  }
  return request.egl_device ? create_egl_context(request.egl_device) : create_auto_context();
}

}  // namespace aolab
