// A scene's triangles in an Embree BVH: what the reference traces against.
#pragma once

#include "scene/scene.hpp"

#include <embree3/rtcore.h>

#include <glm/glm.hpp>

#include <optional>
#include <vector>

namespace aolab {

class RayScene {
 public:
  explicit RayScene(const Scene& scene);
  ~RayScene();
  RayScene(const RayScene&) = delete;
  RayScene& operator=(const RayScene&) = delete;

  RTCScene handle() const { return scene_; }

  struct Hit {
    float distance;
    glm::vec3 geometric_normal;  // unit length, as wound (not yet facing anyone)
  };
  // The nearest triangle along a ray, if any within max_distance.
  std::optional<Hit> intersect(glm::vec3 origin, glm::vec3 direction, float max_distance) const;

 private:
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
};

}  // namespace aolab
