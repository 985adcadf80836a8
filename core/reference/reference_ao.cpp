#include "reference/reference_ao.hpp"

#include "metrics/error_metrics.hpp"
#include "reference/height_field_tracer.hpp"
#include "reference/scene_tracer.hpp"

#include <chrono>
#include <memory>

namespace aolab {

TracedReference trace_reference(const Scene& scene, const Camera& camera, const Image& depth,
                                const ReferenceSettings& settings, const ReferenceProgress& progress) {
  const auto build_start = std::chrono::steady_clock::now();
  const RayScene rays(scene);
  const std::chrono::duration<double> build = std::chrono::steady_clock::now() - build_start;
  const SurfaceLayer points = surface_points(rays, camera, depth);
  std::optional<HeightField> field;
  if (settings.occluders == Occluders::ScreenSpace) {
    std::vector<const SurfaceLayer*> layers{&points};
    SurfaceLayer second;
    if (settings.layers == 2) {
      second = second_layer_points(rays, camera, depth, settings.min_separation);
      layers.push_back(&second);
    }
    field.emplace(layers, camera, depth.width, depth.height);
  }
  Image visibility{depth.width, depth.height, 1, std::vector<float>(depth.pixels.size(), kNoGeometry)};

  trace_rows(depth.height, progress, [&]() -> RowWork {
    std::shared_ptr<PixelTracer> tracer;
    if (field) tracer = std::make_shared<HeightFieldTracer>(*field, settings);
    else tracer = std::make_shared<SceneTracer>(rays, settings);
    return [&, tracer](int y) {
      for (int x = 0; x < depth.width; ++x)
        if (const auto& point = points[static_cast<std::size_t>(y) * depth.width + x])
          visibility.at(x, y) = tracer->visibility(*point, pixel_rotation(x, y));
    };
  });
  return {std::move(visibility), build.count()};
}

}  // namespace aolab
