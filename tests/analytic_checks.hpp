// What the tests of the slice techniques (gtao, vbao) check on the analytic scenes: the AO's error
// against a closed form (tests/closed_forms.hpp) over the floor, and the bent normal at a point.
#pragma once

#include "test_pipelines.hpp"
#include "test_support.hpp"

#include <cmath>
#include <functional>
#include <string>

namespace aolab::test {

struct FloorError {
  double mean_abs = 0;
  double mean_signed = 0;  // AO - closed form: > 0 misses occlusion
  int pixels = 0;
};

// |AO - closed form| over the floor pixels (y = 0) whose `coordinate` is in [nearest, reach).
inline FloorError floor_error(const PipelineRun& run, const std::function<double(glm::vec3)>& coordinate,
                              const std::function<double(double)>& closed_form, double reach, double nearest = 0) {
  const Image depth = run.read("gbuffer", "depth");
  const Image ao = run.read("ao", "ao");
  FloorError error;
  for (int y = 0; y < depth.height; ++y)
    for (int x = 0; x < depth.width; ++x) {
      const glm::vec3 world = unproject(run, {x, y}, depth.at(x, y));
      if (depth.at(x, y) >= run.renderer().camera().far || std::abs(world.y) > 1e-3f) continue;
      const double at = coordinate(world);
      if (at < nearest || at >= reach) continue;
      const double difference = ao.at(x, y) - closed_form(at);
      error.mean_abs += std::abs(difference);
      error.mean_signed += difference;
      ++error.pixels;
    }
  error.mean_abs /= error.pixels;
  error.mean_signed /= error.pixels;
  return error;
}

inline double distance_to_the_wall(glm::vec3 p) { return p.z; }
inline double distance_to_the_contact(glm::vec3 p) { return std::hypot(static_cast<double>(p.x), static_cast<double>(p.z)); }

// The view-space bent normal of the pixel showing `world`, in world space.
inline glm::vec3 bent_normal_at(const PipelineRun& run, glm::vec3 world) {
  const Image bent = run.read("ao", "bent_normal");
  const glm::ivec2 pixel = project(run, world);
  const glm::vec3 view{bent.at(pixel.x, pixel.y, 0), bent.at(pixel.x, pixel.y, 1), bent.at(pixel.x, pixel.y, 2)};
  return glm::inverse(glm::mat3(run.renderer().camera().view)) * view;
}

}  // namespace aolab::test
