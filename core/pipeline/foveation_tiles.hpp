// Where a foveated pass runs how many taps (docs/foveation.md): the target is cut into square
// tiles, each drawn by a program with its share of the taps compiled in, so every loop keeps a
// constant count and unrolls.
#pragma once

#include "pipeline/foveation.hpp"
#include "pipeline/guard_band.hpp"

#include <aolab/host.hpp>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <string>
#include <vector>

namespace aolab {

// The tiles that keep `count` of the pass's `full_count` taps, each drawn as a point
// kFoveationTileSize pixels across, by its centre in normalised device coordinates (a tile at the
// target's top or right edge reaches past it). A point is one primitive to llvmpipe, where two
// triangles would shade the 4x4 blocks on their shared diagonal twice.
struct FoveationTiles {
  int count = 0;
  std::vector<glm::vec2> centers;
};

// The side of a tile in pixels: the eye's resolution barely changes over 32 pixels.
constexpr int kFoveationTileSize = 32;

// The smallest eccentricity (radians) of a pixel centre in the rectangle of pixels [x0, x1) x [y0, y1)
// of a `target_width` x `target_height` target seen through `camera`, from the view ray `center_ray`.
double smallest_eccentricity(const Camera& camera, int target_width, int target_height, glm::dvec3 center_ray, int x0,
                             int y0, int x1, int y1);

// The unit view ray through the foveation's centre, which lies at `foveation.center` of `visible`.
glm::dvec3 foveation_center_ray(const Foveation& foveation, const Camera& camera, int target_width, int target_height,
                                const PixelRectangle& visible);

// The share of the taps kept at eccentricity `eccentricity` (radians), and the count of `full` it runs.
double foveated_share(const Foveation& foveation, double eccentricity);
int foveated_count(int full, double share);

// A tile runs the count of its pixel centre nearest the centre in angle, the largest of its pixels';
// the groups come in decreasing count.
std::vector<FoveationTiles> foveation_tiles(const Foveation& foveation, const Camera& camera, int target_width,
                                            int target_height, const PixelRectangle& visible, int full_count);

// The define that compiles `count` of `full_count` into a program: FOVEATED_SHARE count / full_count
// (common/foveation.glsl).
std::string foveated_share_define(int count, int full_count);

}  // namespace aolab
