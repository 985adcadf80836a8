// Framebuffer objects for sets of attachments, created once and reused every frame.
#pragma once

#include <glad/gl.h>

#include <compare>
#include <cstddef>
#include <map>
#include <utility>
#include <vector>

namespace aolab {

class FramebufferCache {
 public:
  FramebufferCache() = default;
  FramebufferCache(const FramebufferCache&) = delete;
  FramebufferCache& operator=(const FramebufferCache&) = delete;
  ~FramebufferCache();

  struct Attachment {
    GLuint texture = 0;  // 0 leaves the location unbound: writes to it are dropped
    GLint level = 0;
    auto operator<=>(const Attachment&) const = default;
  };

  // Color attachment i is colors[i]. With `depth_test`, a depth buffer of the given size is attached.
  GLuint get(const std::vector<Attachment>& colors, bool depth_test, int width, int height);
  std::size_t depth_bytes() const { return depth_bytes_; }

 private:
  GLuint depth_buffer(int width, int height);

  std::map<std::pair<std::vector<Attachment>, GLuint>, GLuint> framebuffers_;
  std::map<std::pair<int, int>, GLuint> depth_buffers_;
  std::size_t depth_bytes_ = 0;
};

}  // namespace aolab
