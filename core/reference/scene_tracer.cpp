#include "reference/scene_tracer.hpp"

#include <algorithm>

namespace aolab {

SceneTracer::SceneTracer(const RayScene& rays, const ReferenceSettings& settings)
    : rays_(rays), settings_(settings), samples_(settings.rays) {
  rtcInitIntersectContext(&context_);
}

float SceneTracer::visibility(const SurfacePoint& surface, glm::vec2 rotation) {
  const glm::mat3 frame = tangent_frame(surface.normal);
  const glm::vec3 origin = ray_origin(surface);
  double occlusion = 0;
  for (int first = 0; first < samples_.count(); first += kPacket) {
    const int count = std::min(kPacket, samples_.count() - first);
    fill_packet(origin, frame, rotation, first, count);
    occlusion += settings_.falloff == Falloff::None ? occluded_in_packet(count) : obscured_in_packet(count);
  }
  return static_cast<float>(1.0 - occlusion / samples_.count());
}

void SceneTracer::fill_packet(glm::vec3 origin, const glm::mat3& frame, glm::vec2 rotation, int first, int count) {
  RTCRay16& ray = packet_.ray;
  for (int lane = 0; lane < kPacket; ++lane) {
    valid_[lane] = lane < count ? -1 : 0;
    if (lane >= count) continue;
    const glm::vec3 direction = frame * samples_.direction(first + lane, rotation);
    ray.org_x[lane] = origin.x, ray.org_y[lane] = origin.y, ray.org_z[lane] = origin.z;
    ray.dir_x[lane] = direction.x, ray.dir_y[lane] = direction.y, ray.dir_z[lane] = direction.z;
    ray.tnear[lane] = 0.0f;
    ray.tfar[lane] = settings_.radius;
    ray.time[lane] = 0.0f;
    ray.mask[lane] = 0xffffffffu;
    ray.id[lane] = static_cast<unsigned>(lane);
    ray.flags[lane] = 0;
    packet_.hit.geomID[lane] = RTC_INVALID_GEOMETRY_ID;
  }
}

double SceneTracer::occluded_in_packet(int count) {
  rtcOccluded16(valid_, rays_.handle(), &context_, &packet_.ray);
  int blocked = 0;
  for (int lane = 0; lane < count; ++lane) blocked += packet_.ray.tfar[lane] < 0.0f;
  return blocked;
}

double SceneTracer::obscured_in_packet(int count) {
  rtcIntersect16(valid_, rays_.handle(), &context_, &packet_);
  double sum = 0;
  for (int lane = 0; lane < count; ++lane)
    if (packet_.hit.geomID[lane] != RTC_INVALID_GEOMETRY_ID)
      sum += falloff_weight(settings_.falloff, packet_.ray.tfar[lane] / settings_.radius);
  return sum;
}

}  // namespace aolab
