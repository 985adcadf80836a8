// Render targets, reused by format and size (as a frame graph's transient resource cache).
#pragma once

#include <aolab/host.hpp>

#include <cstddef>
#include <vector>

namespace aolab {

class TargetPool {
 public:
  TargetPool() = default;
  TargetPool(const TargetPool&) = delete;
  TargetPool& operator=(const TargetPool&) = delete;
  ~TargetPool();

  Texture acquire(Format format, int width, int height, int levels = 1);
  void release(Texture texture);
  std::size_t bytes_allocated() const { return bytes_allocated_; }
  // Textures created by every pool of the process so far: what a resize or a rebuild costs.
  static std::size_t textures_created();

 private:
  std::vector<Texture> all_;
  std::vector<Texture> free_;
  std::size_t bytes_allocated_ = 0;
};

}  // namespace aolab
