#include "gl/framebuffer_cache.hpp"

#include <stdexcept>
#include <string>

namespace aolab {

FramebufferCache::~FramebufferCache() {
  for (const auto& [key, framebuffer] : framebuffers_) glDeleteFramebuffers(1, &framebuffer);
  for (const auto& [size, renderbuffer] : depth_buffers_) glDeleteRenderbuffers(1, &renderbuffer);
}

GLuint FramebufferCache::depth_buffer(int width, int height) {
  GLuint& renderbuffer = depth_buffers_[{width, height}];
  if (!renderbuffer) {
    glCreateRenderbuffers(1, &renderbuffer);
    glNamedRenderbufferStorage(renderbuffer, GL_DEPTH_COMPONENT32F, width, height);
    depth_bytes_ += 4 * static_cast<std::size_t>(width) * height;
  }
  return renderbuffer;
}

GLuint FramebufferCache::get(const std::vector<Attachment>& colors, bool depth_test, int width, int height) {
  const GLuint depth = depth_test ? depth_buffer(width, height) : 0;
  GLuint& framebuffer = framebuffers_[{colors, depth}];
  if (framebuffer) return framebuffer;

  glCreateFramebuffers(1, &framebuffer);
  std::vector<GLenum> draw_buffers;
  for (std::size_t i = 0; i < colors.size(); ++i) {
    const auto attachment = static_cast<GLenum>(GL_COLOR_ATTACHMENT0 + i);
    if (colors[i].texture) glNamedFramebufferTexture(framebuffer, attachment, colors[i].texture, colors[i].level);
    draw_buffers.push_back(colors[i].texture ? attachment : GL_NONE);
  }
  glNamedFramebufferDrawBuffers(framebuffer, static_cast<GLsizei>(draw_buffers.size()), draw_buffers.data());
  if (depth) glNamedFramebufferRenderbuffer(framebuffer, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
  const GLenum status = glCheckNamedFramebufferStatus(framebuffer, GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("incomplete framebuffer (status 0x" + std::to_string(status) + ")");
  return framebuffer;
}

}  // namespace aolab
