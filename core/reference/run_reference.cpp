#include "reference/run_reference.hpp"

#include "gl/texture_format.hpp"
#include "pipeline/content_hash.hpp"
#include "pipeline/descriptor_lookup.hpp"

#include <span>
#include <stdexcept>

namespace aolab {

namespace {

// Bump when the tracer changes what it computes, so stale cache entries are never read.
constexpr std::string_view kReferenceVersion = "aolab-reference-1";
constexpr std::string_view kScreenSpaceVersion = "aolab-screen-space-3";

std::string cache_key(const Scene& scene, const Camera& camera, const Image& depth, const ReferenceSettings& settings) {
  ContentHash hash;
  hash.add_bytes(std::span(kReferenceVersion));
  for (const Mesh& mesh : scene.meshes) {
    hash.add_bytes(std::span(mesh.positions));
    hash.add_bytes(std::span(mesh.indices));
  }
  hash.add_value(camera.view);
  hash.add_value(camera.projection);
  hash.add_value(camera.far);
  hash.add_value(depth.width);
  hash.add_value(depth.height);
  hash.add_bytes(std::span(depth.pixels));
  hash.add_value(settings.rays);
  hash.add_value(settings.radius);
  hash.add_value(settings.falloff);
  if (settings.occluders == Occluders::ScreenSpace) {  // full references keep the keys they had
    hash.add_bytes(std::span(kScreenSpaceVersion));
    hash.add_value(settings.thickness);
    hash.add_value(settings.march_step_px);
    hash.add_value(settings.layers);
    if (settings.layers == 2) hash.add_value(settings.min_separation);
  }
  return hash.hex();
}

Image gbuffer_depth(const PipelineRun& run) {
  for (const Renderer::Output& output : run.renderer().outputs())
    if (output.slot == "depth" && output.texture.format == Format::R32F) return run.renderer().read_visible(output.texture);
  throw std::runtime_error(run.config().file.string() + ": the pipeline computes no depth output to trace a reference for");
}

std::optional<float> radius_in(const ParamValues& params) {
  const ParamInfo* radius = params.plugin ? find_role(*params.plugin, ParamRole::Radius) : nullptr;
  if (!radius) return std::nullopt;
  return params.real(radius->id);
}

}  // namespace

std::optional<float> ao_radius(const PipelineConfig& config) {
  for (const PassConfig& pass : config.passes) {
    if (auto radius = radius_in(pass.params)) return radius;
    if (pass.base)
      if (auto radius = radius_in(pass.base->params)) return radius;
  }
  return std::nullopt;
}

std::optional<float> second_layer_separation(const PipelineConfig& config) {
  for (const PassConfig& pass : config.passes)
    if (pass.params.plugin && pass.params.has("min_separation")) return pass.params.real("min_separation");
  return std::nullopt;
}

ReferenceRequest reference_request(const PipelineRun& run, const ReferenceSettings& settings,
                                   const std::filesystem::path& cache_dir) {
  ReferenceRequest request{run.scene(), run.renderer().camera(), gbuffer_depth(run), settings, {}};
  if (!cache_dir.empty())
    request.cache_file = cache_entry_file(cache_dir, cache_key(request.scene, request.camera, request.depth, settings));
  return request;
}

RunReference resolve_reference(const ReferenceRequest& request, const ReferenceProgress& progress) {
  RunReference reference;
  reference.settings = request.settings;
  reference.depth = request.depth;
  reference.cache_file = request.cache_file;
  const EntryLabel label =
      entry_label(request.cache_file.stem().string(), request.settings, request.depth.width, request.depth.height);
  if (!request.cache_file.empty())
    if (std::optional<Image> cached = load_cached(request.cache_file, label)) {
      reference.visibility = std::move(*cached);
      reference.from_cache = true;
      return reference;
    }
  TracedReference traced = trace_reference(request.scene, request.camera, request.depth, request.settings, progress);
  reference.visibility = std::move(traced.visibility);
  reference.bvh_build_seconds = traced.bvh_build_seconds;
  if (!request.cache_file.empty()) store_cached(request.cache_file, label, reference.visibility);
  return reference;
}

RunReference reference_for_run(const PipelineRun& run, const ReferenceSettings& settings,
                               const std::filesystem::path& cache_dir, const ReferenceProgress& progress) {
  return resolve_reference(reference_request(run, settings, cache_dir), progress);
}

std::vector<AoImage> ao_images(const PipelineRun& run) {
  std::vector<AoImage> images;
  for (const Renderer::Output& output : run.renderer().outputs())
    if (output.slot == "ao" && gl_format(output.texture.format).channels == 1)
      images.push_back({output.pass, output.slot, run.renderer().read_visible(output.texture)});
  return images;
}

}  // namespace aolab
