// A depth pyramid built each frame from a depth input (SAO's, McGuire et al. 2012): level 0 the
// depth itself, each coarser level one of the four texels below it (common/depth_downsample.frag),
// so taps far from the centre can read a small level and touch few cache lines. The one way a pass
// reads depth through levels: it declares `DepthPyramid::param()`, compiles its program with
// `with_define` and draws with `draw`; its shader reads every tap through common/depth_pyramid.glsl.
#pragma once

#include <aolab/host.hpp>

#include <algorithm>
#include <bit>
#include <string>
#include <vector>

namespace aolab {

class DepthPyramid {
 public:
  // The parameter `levels`, the same in every pass that reads a pyramid. Off (1) by default except
  // in SAO, which is built on it: on llvmpipe the pyramid costs more than the cache misses it
  // saves (docs/results.md, "Does a depth pyramid pay?"). A choice of how the taps are read, not of
  // what is estimated, so not tuned.
  static constexpr ParamInfo param(int default_levels = 1) {
    return {.id = "levels", .label = "Pyramid levels", .type = ParamType::Int,
            .default_value = static_cast<double>(default_levels), .min = 1.0, .max = 8.0, .unit = "",
            .role = ParamRole::Cost,
            .doc = "Depth pyramid levels including full resolution: a tap h pixels from the pixel reads level "
                   "floor(log2 h) - 3, so taps 16 px or farther read coarser levels (fewer cache lines at large "
                   "radii and sizes); 1 builds no pyramid and reads full resolution only.",
            .tunable = false};
  }

  explicit DepthPyramid(Host& host) : host_(host), downsample_(host.program("common/depth_downsample.frag")) {}

  static bool enabled(const ParamValues& params) { return params.integer("levels") > 1; }

  // `defines` with DEPTH_PYRAMID added where the parameters build a pyramid.
  static std::vector<std::string> with_define(const ParamValues& params, std::vector<std::string> defines) {
    if (enabled(params)) defines.emplace_back("DEPTH_PYRAMID");
    return defines;
  }

  // The pass's full-screen draw of `program` (built with with_define). With a pyramid, it is built
  // from the depth input and bound, timed as the sections "pyramid" and "taps"; u_levels is the
  // count built, fewer than `levels` when the image is too small for them.
  void draw(const Frame& frame, ProgramId program) {
    if (!enabled(*frame.params)) {
      host_.fullscreen(frame, program);
      return;
    }
    host_.begin_section("pyramid");
    const Texture pyramid = build(frame, frame.input("depth"), frame.params->integer("levels"));
    host_.end_section();
    host_.begin_section("taps");
    host_.fullscreen(frame, program, {.textures = {{"depth_pyramid", pyramid}}, .uniforms = {{"u_levels", pyramid.levels}}});
    host_.end_section();
    host_.release(pyramid);
  }

 private:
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

  Host& host_;
  ProgramId downsample_;
};

}  // namespace aolab
