// A depth pyramid built each frame from a depth input (SAO's, McGuire et al. 2012): level 0 the
// depth itself, each coarser level one of the four texels below it (common/depth_downsample.frag),
// so taps far from the centre can read a small level and touch few cache lines. For the passes of
// techniques that tap far; shaders read it through common/depth_pyramid.glsl.
#pragma once

#include <aolab/host.hpp>

#include <algorithm>
#include <bit>

namespace aolab {

class DepthPyramid {
 public:
  explicit DepthPyramid(Host& host) : host_(host), downsample_(host.program("common/depth_downsample.frag")) {}

  // A pooled texture with min(wanted_levels, what fits) levels; release it with host.release.
  Texture build(const Frame& frame, const Texture& depth, int wanted_levels) {
    const int fitting = static_cast<int>(std::bit_width(static_cast<unsigned>(std::max(depth.width, depth.height))));
    const Texture pyramid = host_.acquire(Format::R32F, depth.width, depth.height, std::min(wanted_levels, fitting));
    host_.copy(depth, pyramid);
    for (int level = 1; level < pyramid.levels; ++level)
      host_.fullscreen(frame, downsample_,
                       {.textures = {{"depth_pyramid", pyramid}},
                        .targets = {pyramid.mip(level)},
                        .uniforms = {{"u_source_level", level - 1}}});
    return pyramid;
  }

  // A full-screen draw of `program` over a pyramid of `wanted_levels` built from the depth input,
  // timed as the sections "pyramid" and "taps". u_levels is the count built, which is fewer than
  // wanted when the image is too small for them.
  void draw(const Frame& frame, ProgramId program, int wanted_levels) {
    host_.begin_section("pyramid");
    const Texture pyramid = build(frame, frame.input("depth"), wanted_levels);
    host_.end_section();
    host_.begin_section("taps");
    host_.fullscreen(frame, program, {.textures = {{"depth_pyramid", pyramid}}, .uniforms = {{"u_levels", pyramid.levels}}});
    host_.end_section();
    host_.release(pyramid);
  }

 private:
  Host& host_;
  ProgramId downsample_;
};

}  // namespace aolab
