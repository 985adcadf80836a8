#include "reference/run_reference.hpp"

#include "gl/texture_format.hpp"
#include "pipeline/content_hash.hpp"
#include "pipeline/descriptor_lookup.hpp"

#include <cstdlib>
#include <iostream>
#include <span>
#include <stdexcept>

namespace aolab {

namespace {

// Bump when the tracer changes what it computes, so stale cache entries are never read.
constexpr std::string_view kReferenceVersion = "aolab-reference-1";
constexpr std::string_view kScreenSpaceVersion = "aolab-screen-space-2";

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

// Written beside its final name and renamed, so an interrupted run never leaves half a file. A
// cache that cannot be written costs the next run a trace, not this run its result.
void store_or_warn(const std::filesystem::path& file, const Image& image) {
  try {
    std::filesystem::create_directories(file.parent_path());
    const std::filesystem::path partial = file.string() + ".partial";
    write_pfm(partial, image);
    std::filesystem::rename(partial, file);
  } catch (const std::exception& error) {
    std::cerr << "aolab: warning: the reference was not cached: " << error.what() << "\n";
  }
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

std::filesystem::path reference_cache_dir() {
  if (const char* dir = std::getenv("AOLAB_CACHE_DIR"); dir && *dir) return std::filesystem::path(dir) / "reference";
  if (const char* dir = std::getenv("XDG_CACHE_HOME"); dir && *dir)
    return std::filesystem::path(dir) / "aolab" / "reference";
  if (const char* home = std::getenv("HOME"); home && *home)
    return std::filesystem::path(home) / ".cache" / "aolab" / "reference";
  return std::filesystem::temp_directory_path() / "aolab" / "reference";
}

ReferenceRequest reference_request(const PipelineRun& run, const ReferenceSettings& settings,
                                   const std::filesystem::path& cache_dir) {
  ReferenceRequest request{run.scene(), run.renderer().camera(), gbuffer_depth(run), settings, {}};
  if (!cache_dir.empty())
    request.cache_file = cache_dir / (cache_key(request.scene, request.camera, request.depth, settings) + ".pfm");
  return request;
}

RunReference resolve_reference(const ReferenceRequest& request, const ReferenceProgress& progress) {
  RunReference reference;
  reference.settings = request.settings;
  reference.depth = request.depth;
  reference.cache_file = request.cache_file;
  if (!request.cache_file.empty() && std::filesystem::exists(request.cache_file)) {
    reference.visibility = read_pfm(request.cache_file);
    reference.from_cache = true;
    return reference;
  }
  reference.visibility = trace_reference(request.scene, request.camera, request.depth, request.settings, progress);
  if (!request.cache_file.empty()) store_or_warn(request.cache_file, reference.visibility);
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
