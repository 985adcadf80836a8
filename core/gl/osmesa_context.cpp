#include "gl/context.hpp"
#include "gl/gl_loader.hpp"

#include <GL/osmesa.h>

#include <vector>

namespace aolab {
namespace {

struct OsmesaDeleter {
  void operator()(osmesa_context* context) const { OSMesaDestroyContext(context); }
};
using OsmesaHandle = std::unique_ptr<osmesa_context, OsmesaDeleter>;

// The default framebuffer is never read: all rendering goes to framebuffer objects.
constexpr int kPlaceholderSize = 16;
using Placeholder = std::vector<unsigned char>;

OSMesaContext create_core_context(int major, int minor) {
  const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA,
                            OSMESA_DEPTH_BITS, 0,
                            OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION, major,
                            OSMESA_CONTEXT_MINOR_VERSION, minor,
                            0};
  return OSMesaCreateContextAttribs(attributes, nullptr);
}

void make_current(OSMesaContext context, Placeholder& placeholder) {
  if (!OSMesaMakeCurrent(context, placeholder.data(), GL_UNSIGNED_BYTE, kPlaceholderSize, kPlaceholderSize))
    throw ContextError("OSMesa: cannot make the context current");
}

// Without 4.5, the newest core context Mesa gives says which version there is.
[[noreturn]] void throw_without_core_45() {
  const OsmesaHandle fallback(create_core_context(3, 1));
  if (!fallback) throw ContextError("OSMesa: cannot create an OpenGL core context");
  Placeholder placeholder(kPlaceholderSize * kPlaceholderSize * 4);
  make_current(fallback.get(), placeholder);
  throw_version_too_old("OSMesa", OSMesaGetProcAddress);
}

OSMesaContext create_core_45_context() {
  OSMesaContext context = create_core_context(4, 5);
  if (!context) throw_without_core_45();
  return context;
}

class OsmesaContext final : public GlContext {
 public:
  OsmesaContext() : context_(create_core_45_context()) {
    make_current();
    load_gl(OSMesaGetProcAddress);
    renderer_ = "osmesa: " + current_renderer();
  }

  void make_current() override { aolab::make_current(context_.get(), placeholder_); }

 private:
  OsmesaHandle context_;
  Placeholder placeholder_ = Placeholder(kPlaceholderSize * kPlaceholderSize * 4);
};

}  // namespace

std::unique_ptr<GlContext> create_osmesa_context() { return std::make_unique<OsmesaContext>(); }

}  // namespace aolab
