// A depth pyramid read at one level per pixel (common/pixel_level.glsl), for the passes of
// techniques whose taps span a world-space radius and so twice as many pixels at twice the size.
// The pass declares a float parameter `level_reach` (pixels, 0 = off): with it on, a pixel whose
// taps reach farther reads them all from the finest level on which they reach no farther than
// that, and the pass compiles the reads in with the define PIXEL_LEVELS.
#pragma once

#include <aolab/depth_pyramid.hpp>
#include <aolab/host.hpp>

#include <string>
#include <vector>

namespace aolab {

class PixelLevelPyramid {
 public:
  // The parameter's declaration. Off by default: on llvmpipe the pyramid and the per-lane level
  // cost more than the cache misses they save (docs/results-notebook.md, "Fourth round").
  // A choice of how the taps are read, not of what is estimated, so not tuned.
  static constexpr ParamInfo kParam{
      .id = "level_reach", .label = "Full-resolution reach", .type = ParamType::Float, .default_value = 0.0,
      .min = 0.0, .max = 4096.0, .unit = "px", .role = ParamRole::Cost,
      .doc = "Radius in pixels up to which a pixel reads full-resolution depth: a wider disk reads all its taps from "
             "the depth pyramid level on which it spans at most this many texels (fewer cache lines at large sizes); "
             "0 builds no pyramid.",
      .tunable = false};

  // Levels including full resolution: a reach up to 8 `level_reach` is brought within it.
  static constexpr int kLevels = 4;

  explicit PixelLevelPyramid(Host& host) : host_(host), pyramid_(host) {}

  static bool enabled(const ParamValues& params) { return params.number("level_reach") > 0.0; }

  // `defines` with PIXEL_LEVELS added where the parameters turn the pyramid on.
  static std::vector<std::string> with_define(const ParamValues& params, std::vector<std::string> defines) {
    if (enabled(params)) defines.emplace_back("PIXEL_LEVELS");
    return defines;
  }

  // The pass's full-screen draw of `program` (built with with_define), the pyramid bound where it is on.
  void draw(const Frame& frame, ProgramId program) {
    if (!enabled(*frame.params)) {
      host_.fullscreen(frame, program);
      return;
    }
    pyramid_.draw(frame, program, kLevels);
  }

 private:
  Host& host_;
  DepthPyramid pyramid_;
};

}  // namespace aolab
