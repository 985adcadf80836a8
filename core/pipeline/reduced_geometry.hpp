// What the passes at one reduced scale (pass_scale.hpp) share: the frame's depth and normal
// downsampled once a frame, and the joint bilateral upsample (common/upsample.glsl) that brings
// their outputs back to the frame's resolution without haloes at depth edges, either as a pass of
// its own or inside a full-resolution pass that reads its input through it.
#pragma once

#include <aolab/host.hpp>

#include <string>
#include <vector>

namespace aolab {

// The size of an image `scale` times `size`, rounded up so that every full-resolution texel lies
// in some reduced one.
int reduced_size(int size, float scale);

class ReducedGeometry {
 public:
  // Of `full_depth` (and `full_normal` unless it is empty, when passes at this scale read no normals
  // and the upsample weighs depth alone) at `scale` of their size.
  ReducedGeometry(Host& host, float scale, Texture full_depth, Texture full_normal);

  Texture depth() const { return depth_; }
  Texture normal() const { return normal_; }

  // Downsamples this frame's geometry; `frame` is that of the pass it runs for.
  void downsample(const Frame& frame);
  // `reduced`, an image of this scale's size, into `full`, one of the frame's size.
  void upsample(const Frame& frame, const Texture& reduced, const Texture& full);

  // What a full-resolution pass that upsamples an input of this scale and `format` on reading it
  // is built with, and the textures it reads besides.
  std::vector<std::string> upsample_defines(Format format) const;
  std::vector<NamedTexture> upsample_textures() const;

 private:
  Host& host_;
  Texture full_depth_, full_normal_;
  Texture depth_, normal_, key_;
  ProgramId downsample_ = 0;
  ProgramId upsample_[2] = {};  // [the image has one channel]
};

}  // namespace aolab
