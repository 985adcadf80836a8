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

  // The unit geometric normal, as wound, of the nearest triangle along a ray within max_distance.
  std::optional<glm::vec3> hit_normal(glm::vec3 origin, glm::vec3 direction, float max_distance) const;

 private:
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
};

}  // namespace aolab
