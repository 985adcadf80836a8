#include "reference/height_field_tracer.hpp"

namespace aolab {

float HeightFieldTracer::visibility(const SurfacePoint& surface, glm::vec2 rotation) {
  const glm::mat3 to_view = glm::mat3(field_.view()) * tangent_frame(surface.normal);
  const glm::vec3 origin = glm::vec3(field_.view() * glm::vec4(ray_origin(surface), 1.0f));
  double occlusion = 0;
  for (int i = 0; i < samples_.count(); ++i) {
    const glm::vec3 direction = to_view * samples_.direction(i, rotation);
    if (const auto hit =
            field_.first_hit(origin, direction, settings_.radius, settings_.thickness, settings_.march_step_px))
      occlusion += falloff_weight(settings_.falloff, *hit / settings_.radius);
  }
  return static_cast<float>(1.0 - occlusion / samples_.count());
}

}  // namespace aolab
