// The full reference's tracer: the rays against every triangle of the scene with Embree, in
// packets of 16 (rtcOccluded16, or rtcIntersect16 when a falloff needs the hit distance).
#pragma once

#include "reference/hemisphere_samples.hpp"
#include "reference/pixel_tracer.hpp"
#include "reference/ray_scene.hpp"
#include "reference/reference_ao.hpp"

namespace aolab {

class SceneTracer final : public PixelTracer {
 public:
  SceneTracer(const RayScene& rays, const ReferenceSettings& settings);
  float visibility(const SurfacePoint& surface, glm::vec2 rotation) override;

 private:
  static constexpr int kPacket = 16;

  void fill_packet(glm::vec3 origin, const glm::mat3& frame, glm::vec2 rotation, int first, int count);
  double occluded_in_packet(int count);
  double obscured_in_packet(int count);

  const RayScene& rays_;
  const ReferenceSettings& settings_;
  HemisphereSamples samples_;
  RTCIntersectContext context_;
  alignas(64) RTCRayHit16 packet_;
  alignas(64) int valid_[kPacket];
};

}  // namespace aolab
