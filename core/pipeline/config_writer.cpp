#include "pipeline/config_writer.hpp"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <stdexcept>

#include "io/config_values.hpp"
#include "scene/scene_loader.hpp"

namespace aolab {

namespace {

YAML::Emitter& operator<<(YAML::Emitter& out, glm::vec3 v) {
  return out << YAML::Flow << YAML::BeginSeq << format_number(v.x) << format_number(v.y) << format_number(v.z)
             << YAML::EndSeq;
}

void write_value(YAML::Emitter& out, const ParamInfo& info, const std::vector<double>& value) {
  switch (info.type) {
    case ParamType::Bool:
      out << (value.front() != 0.0);
      break;
    case ParamType::Enum:
      out << info.choices[static_cast<std::size_t>(value.front())];
      break;
    case ParamType::FloatList:
      out << YAML::Flow << YAML::BeginSeq;
      for (double element : value) out << format_number(element);
      out << YAML::EndSeq;
      break;
    default:
      out << format_number(value.front());
  }
}

void write_params(YAML::Emitter& out, const ParamValues& params) {
  out << YAML::Key << "params" << YAML::Value << YAML::BeginMap;
  for (std::uint32_t i = 0; i < params.plugin->param_count; ++i)
    write_value(out << YAML::Key << params.plugin->params[i].id << YAML::Value, params.plugin->params[i],
                params.values[i]);
  out << YAML::EndMap;
}

void write_foveation(YAML::Emitter& out, const Foveation& foveation) {
  out << YAML::Key << "foveation" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "center"
      << YAML::Value << YAML::BeginSeq << format_number(foveation.center.x) << format_number(foveation.center.y)
      << YAML::EndSeq << YAML::Key << "inner_deg" << YAML::Value << format_number(foveation.inner_deg) << YAML::Key
      << "outer_deg" << YAML::Value << format_number(foveation.outer_deg) << YAML::Key << "min_fraction" << YAML::Value
      << format_number(foveation.min_fraction) << YAML::EndMap;
}

void write_pass(YAML::Emitter& out, const PassConfig& pass) {
  out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << pass.name << YAML::Key << "plugin" << YAML::Value
      << pass.plugin;
  if (pass.params.plugin->param_count > 0) write_params(out, pass.params);
  if (pass.base) {
    out << YAML::Key << "base" << YAML::Value << YAML::BeginMap << YAML::Key << "plugin" << YAML::Value
        << pass.base->plugin;
    if (pass.base->params.plugin->param_count > 0) write_params(out, pass.base->params);
    out << YAML::EndMap;
  }
  if (pass.foveation) write_foveation(out, *pass.foveation);
  if (pass.scale.factor != 1.0f) out << YAML::Key << "scale" << YAML::Value << pass.scale.factor;
  if (!pass.inputs.empty()) {
    out << YAML::Key << "inputs" << YAML::Value << YAML::Flow << YAML::BeginMap;
    for (const InputBinding& input : pass.inputs)
      out << YAML::Key << input.slot << YAML::Value << input.pass + "." + input.output;
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
}

std::string scene_value(const std::string& scene) {
  return scene_file_kind(scene) ? std::filesystem::absolute(scene).lexically_normal().string() : scene;
}

}  // namespace

std::string pipeline_yaml(const PipelineConfig& config) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "output" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "width" << YAML::Value
      << config.width << YAML::Key << "height" << YAML::Value << config.height;
  if (config.guard_band > 0) out << YAML::Key << "guard_band" << YAML::Value << format_number(config.guard_band);
  out << YAML::EndMap;
  out << YAML::Key << "scene" << YAML::Value << scene_value(config.scene);
  const CameraConfig& camera = config.camera;
  out << YAML::Key << "camera" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "eye" << YAML::Value
      << camera.eye << YAML::Key << "target" << YAML::Value << camera.target << YAML::Key << "up" << YAML::Value
      << camera.up << YAML::Key << "fov_y_deg" << YAML::Value << format_number(camera.fov_y_deg) << YAML::Key << "near"
      << YAML::Value << format_number(camera.near) << YAML::Key << "far" << YAML::Value << format_number(camera.far);
  if (camera.jitter_px != glm::vec2(0.0f))
    out << YAML::Key << "jitter_px" << YAML::Value << YAML::Flow << YAML::BeginSeq << format_number(camera.jitter_px.x)
        << format_number(camera.jitter_px.y) << YAML::EndSeq;
  out << YAML::EndMap;
  out << YAML::Key << "passes" << YAML::Value << YAML::BeginSeq;
  for (const PassConfig& pass : config.passes) write_pass(out, pass);
  out << YAML::EndSeq << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

void write_pipeline_yaml(const std::filesystem::path& file, const PipelineConfig& config) {
  std::ofstream stream(file);
  stream << "# Saved by aolab view from " << config.file.string() << "\n" << pipeline_yaml(config);
  if (!stream.flush()) throw std::runtime_error("cannot write " + file.string());
}

}  // namespace aolab
