// The screen-space limit's tracer: the full reference's very rays, marched through a HeightField
// instead of the scene.
#pragma once

#include "reference/height_field.hpp"
#include "reference/hemisphere_samples.hpp"
#include "reference/pixel_tracer.hpp"
#include "reference/reference_ao.hpp"

namespace aolab {

class HeightFieldTracer final : public PixelTracer {
 public:
  HeightFieldTracer(const HeightField& field, const ReferenceSettings& settings)
      : field_(field), settings_(settings), samples_(settings.rays) {}
  float visibility(const SurfacePoint& surface, glm::vec2 rotation) override;

 private:
  const HeightField& field_;
  const ReferenceSettings& settings_;
  HemisphereSamples samples_;
};

}  // namespace aolab
