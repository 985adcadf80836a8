// The second layer's test case for the slice techniques (gtao, vbao): a slat 0.2 m tall and 0.05 m
// thick whose back face is 0.35 m in front of a wall, seen head-on from 4 m at 128x96, the radius
// reaching the wall behind it. As a height field the slat is solid down to the wall; with depth2
// (the wall, 0.2 m or more past the slat's front) a technique can see the space between them open.
#pragma once

#include "test_support.hpp"

#include "reference/run_reference.hpp"

#include <cmath>
#include <memory>
#include <string>

namespace aolab::test {

// The G-buffer (min_separation 0.2 m) and an AO pass `ao` of `plugin` with `params` (YAML), its
// depth2 input wired when `second_layer`.
inline std::unique_ptr<PipelineRun> slat_wall_run(const std::string& plugin, const std::string& params,
                                                  bool second_layer) {
  const std::string scene = write_file(temp_dir() / "slat.yaml",
                                       "instances:\n"
                                       "  - {name: wall, shape: plane, size: [8, 8], rotate_deg: [90, 0, 0]}\n"
                                       "  - {name: slat, shape: box, size: [4, 0.2, 0.05], translate: [0, 0, 0.4]}\n")
                                .string();
  auto run = make_run("output: {width: 128, height: 96}\nscene: " + scene +
                      "\ncamera: {eye: [0, 0, 4], target: [0, 0, 0], fov_y_deg: 40}\npasses:\n"
                      "  - {name: gbuffer, plugin: gbuffer, params: {min_separation: 0.2}}\n"
                      "  - {name: ao, plugin: " + plugin + ", params: " + params +
                      ", inputs: {depth: gbuffer.depth, normal: gbuffer.normal" +
                      (second_layer ? ", depth2: gbuffer.depth2" : "") + "}}\n");
  run->render(1);
  return run;
}

// The 128-ray reference (R 1 m, no falloff) of a slat_wall_run.
inline Image slat_wall_truth(const PipelineRun& run) {
  return reference_for_run(run, {128, 1.0f, Falloff::None}, temp_dir()).visibility;
}

struct WallMean {
  double visibility = 0, truth = 0, abs_error = 0;  // mean AO, mean truth and mean |AO - truth|
  int pixels = 0;
};

// Over the wall within 0.7 m above and below the slat, away from the wall's ends.
inline WallMean wall_mean(const PipelineRun& run, const Image& truth) {
  const Image depth = run.read("gbuffer", "depth");
  const Image ao = run.read("ao", "ao");
  WallMean mean;
  for (int y = 0; y < depth.height; ++y)
    for (int x = 0; x < depth.width; ++x) {
      const glm::vec3 world = unproject(run, {x, y}, depth.at(x, y));
      if (std::abs(world.z) > 1e-3f || std::abs(world.x) > 1.0f || std::abs(world.y) > 0.7f) continue;
      mean.visibility += ao.at(x, y);
      mean.truth += truth.at(x, y);
      mean.abs_error += std::abs(ao.at(x, y) - truth.at(x, y));
      ++mean.pixels;
    }
  for (double* sum : {&mean.visibility, &mean.truth, &mean.abs_error}) *sum /= mean.pixels;
  return mean;
}

}  // namespace aolab::test
