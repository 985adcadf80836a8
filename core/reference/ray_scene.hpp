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
    float distance;     // along the ray, in units of its direction's length
    glm::vec3 normal;   // unit, geometric, as wound
  };
  // The nearest triangle along a ray between distances `near` and `far`.
  std::optional<Hit> nearest_hit(glm::vec3 origin, glm::vec3 direction, float near, float far) const;

 private:
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
};

}  // namespace aolab
