#include "gl/context.hpp"
#include "gl/gl_loader.hpp"

#include <GL/osmesa.h>

#include <stdexcept>
#include <vector>

namespace aolab {
namespace {

struct OsmesaDeleter {
  void operator()(osmesa_context* context) const { OSMesaDestroyContext(context); }
};

OSMesaContext create_core_context() {
  const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA,
                            OSMESA_DEPTH_BITS, 0,
                            OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION, 4,
                            OSMESA_CONTEXT_MINOR_VERSION, 5,
                            0};
  OSMesaContext context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!context) throw std::runtime_error("OSMesa: cannot create an OpenGL 4.5 core context");
  return context;
}

class OsmesaContext final : public GlContext {
 public:
  OsmesaContext() : context_(create_core_context()) {
    make_current();
    load_gl(OSMesaGetProcAddress);
    renderer_ = current_renderer();
  }

  void make_current() override {
    if (!OSMesaMakeCurrent(context_.get(), placeholder_.data(), GL_UNSIGNED_BYTE, kPlaceholderSize,
                           kPlaceholderSize))
      throw std::runtime_error("OSMesa: cannot make the context current");
  }

 private:
  // The default framebuffer is never read: all rendering goes to framebuffer objects.
  static constexpr int kPlaceholderSize = 16;

  std::unique_ptr<osmesa_context, OsmesaDeleter> context_;
  std::vector<unsigned char> placeholder_ = std::vector<unsigned char>(kPlaceholderSize * kPlaceholderSize * 4);
};

}  // namespace

std::unique_ptr<GlContext> create_osmesa_context() { return std::make_unique<OsmesaContext>(); }

}  // namespace aolab
