// load_pipeline: the config file and its overrides, read into a PipelineConfig and validated.
#include "pipeline/pipeline_config.hpp"

#include "pipeline/config_node.hpp"
#include "pipeline/config_overrides.hpp"
#include "pipeline/config_values.hpp"
#include "pipeline/did_you_mean.hpp"
#include "pipeline/input_wiring.hpp"
#include "pipeline/pass_reader.hpp"
#include "pipeline/source_map.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <fstream>
#include <iterator>

namespace aolab {
namespace {

constexpr NumberRange kImageSize{1, 16384, ""};

std::string read_text(const std::filesystem::path& file, const SourceMap& sources) {
  std::error_code error;
  std::ifstream stream(file, std::ios::binary);
  if (!std::filesystem::is_regular_file(file, error) || !stream)
    throw ConfigError(sources.whole_file(), "cannot read file");
  return {std::istreambuf_iterator<char>(stream), std::istreambuf_iterator<char>()};
}

YAML::Node parse_yaml(const std::string& text, const SourceMap& sources) {
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& error) {
    throw ConfigError(sources.position(error.mark), "YAML syntax error: " + error.msg);
  }
}

void read_output(const ConfigNode& output, PipelineConfig& config) {
  output.expect_keys({"width", "height"});
  config.width = static_cast<int>(read_integer(output.at("width"), kImageSize));
  config.height = static_cast<int>(read_integer(output.at("height"), kImageSize));
}

std::string read_scene(const ConfigNode& node, std::span<const std::string> scene_names) {
  const std::string scene = read_name(node);
  if (std::find(scene_names.begin(), scene_names.end(), scene) != scene_names.end()) return scene;
  const std::vector<std::string_view> known(scene_names.begin(), scene_names.end());
  node.fail("unknown scene '" + scene + "'" + did_you_mean(scene, known) + "; the scenes are " + list_names(known));
}

float read_fov(const ConfigNode& node) {
  const double degrees = read_number(node);
  if (degrees <= 0 || degrees >= 180)
    node.fail(node.key() + " = " + node.yaml().Scalar() + " must be between 0 and 180 degrees, exclusive");
  return static_cast<float>(degrees);
}

// Near and far are optional, so a bad pair is reported where the config sets one of them.
void read_depth_range(const ConfigNode& camera_node, CameraConfig& camera) {
  const std::optional<ConfigNode> near = camera_node.find("near");
  const std::optional<ConfigNode> far = camera_node.find("far");
  if (near) camera.near = static_cast<float>(read_number(*near));
  if (far) camera.far = static_cast<float>(read_number(*far));
  if (near && camera.near <= 0) near->fail(near->key() + " = " + near->yaml().Scalar() + " must be greater than 0");
  if (camera.far <= camera.near)
    (far ? *far : *near)
        .fail("camera.far (" + format_number(camera.far) + ") must be greater than camera.near (" +
              format_number(camera.near) + ")");
}

void check_view_direction(const ConfigNode& camera_node, const CameraConfig& camera) {
  const glm::vec3 forward = camera.target - camera.eye;
  if (glm::length(forward) == 0.0f) camera_node.at("target").fail("camera.target must differ from camera.eye");
  if (glm::length(glm::cross(forward, camera.up)) == 0.0f) {
    const std::optional<ConfigNode> up = camera_node.find("up");
    (up ? *up : camera_node).fail("camera.up must be non-zero and not parallel to the view direction");
  }
}

CameraConfig read_camera(const ConfigNode& node) {
  node.expect_keys({"eye", "target", "up", "fov_y_deg", "near", "far"});
  CameraConfig camera;
  camera.eye = read_vec3(node.at("eye"));
  camera.target = read_vec3(node.at("target"));
  if (const std::optional<ConfigNode> up = node.find("up")) camera.up = read_vec3(*up);
  camera.fov_y_deg = read_fov(node.at("fov_y_deg"));
  read_depth_range(node, camera);
  check_view_direction(node, camera);
  return camera;
}

void check_unique_name(const std::vector<PassConfig>& earlier, const PassConfig& pass) {
  for (const PassConfig& other : earlier)
    if (other.name == pass.name)
      throw ConfigError(pass.location,
                        "duplicate pass name '" + pass.name + "', first used at " + other.location.str());
}

std::vector<PassConfig> read_passes(const ConfigNode& node, const PluginRegistry& plugins) {
  const std::vector<ConfigNode> elements = node.elements();
  if (elements.empty()) node.fail("passes must list at least one pass");
  std::vector<PassConfig> passes;
  for (const ConfigNode& element : elements) {
    PassConfig pass = read_pass(element, plugins);
    check_unique_name(passes, pass);
    passes.push_back(std::move(pass));
  }
  return passes;
}

PipelineConfig read_pipeline(const ConfigNode& root, const PluginRegistry& plugins,
                             std::span<const std::string> scene_names) {
  root.expect_keys({"output", "scene", "camera", "passes"});
  PipelineConfig config;
  read_output(root.at("output"), config);
  if (const std::optional<ConfigNode> scene = root.find("scene")) config.scene = read_scene(*scene, scene_names);
  config.camera = read_camera(root.at("camera"));
  config.passes = read_passes(root.at("passes"), plugins);
  return config;
}

}  // namespace

PipelineConfig load_pipeline(const std::filesystem::path& file, std::span<const std::string> overrides,
                             const PluginRegistry& plugins, std::span<const std::string> scene_names) {
  SourceMap sources(file);
  YAML::Node tree = parse_yaml(read_text(file, sources), sources);
  ConfigNode(tree, sources).expect_map();  // before overrides, which write into the map
  apply_overrides(tree, overrides, sources);
  PipelineConfig config = read_pipeline(ConfigNode(tree, sources), plugins, scene_names);
  config.file = file;
  check_wiring(config);
  return config;
}

}  // namespace aolab
