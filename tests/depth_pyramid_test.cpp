// The depth pyramid's coarse levels are rounded down in size: a far tap in the last rows of an
// image whose height is no multiple of 2^level must read the level's last texel, not outside it
// (a zero depth there is a point at the eye, a false occluder of everything within the radius).
#include "test_support.hpp"

#include <gtest/gtest.h>

namespace aolab::test {
namespace {

TEST(DepthPyramid, FarTapsInTheLastRowsFindNoFalseOccluder) {
  // 36 rows: levels 3 and 4 have 4 and 2 rows, which cover 32 of them.
  auto run = make_run(R"(output: {width: 64, height: 36}
scene: plane
camera: {eye: [0, 3, 3], target: [0, 0, 0], fov_y_deg: 50}
passes:
  - {name: gbuffer, plugin: gbuffer}
  - {name: ao, plugin: sao, params: {radius: 10}, inputs: {depth: gbuffer.depth}}
)");
  run->render(1);
  // An open plane; SAO's own far taps (clamped at the edge, read from coarse levels) leave it at
  // 0.95 on average, the reads outside the levels took it to 0.84.
  EXPECT_GT(channel_stats(run->read("ao", "ao")).mean, 0.93);
}

}  // namespace
}  // namespace aolab::test
