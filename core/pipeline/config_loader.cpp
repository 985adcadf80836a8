// load_pipeline: the config file and its overrides, read into a PipelineConfig and validated.
#include "pipeline/pipeline_config.hpp"

#include "io/config_node.hpp"
#include "io/config_values.hpp"
#include "io/did_you_mean.hpp"
#include "io/input_path.hpp"
#include "io/source_map.hpp"
#include "io/yaml_file.hpp"
#include "pipeline/config_overrides.hpp"
#include "pipeline/input_wiring.hpp"
#include "pipeline/pass_reader.hpp"
#include "scene/scene_loader.hpp"

#include <glm/geometric.hpp>

#include <algorithm>

namespace aolab {
namespace {

constexpr NumberRange kImageSize{1, 16384, ""};
constexpr NumberRange kGuardBand{0, 0.5, "of the width and height per side"};
constexpr NumberRange kJitter{-1, 1, "px"};

void read_output(const ConfigNode& output, PipelineConfig& config) {
  output.expect_keys({"width", "height", "guard_band"});
  config.width = static_cast<int>(read_integer(output.at("width"), kImageSize));
  config.height = static_cast<int>(read_integer(output.at("height"), kImageSize));
  if (const std::optional<ConfigNode> guard_band = output.find("guard_band"))
    config.guard_band = read_number(*guard_band, kGuardBand);
}

// A scene file named in the config is relative to the config's folder; one named on the command
// line (--scene, --set scene=...) to the working directory, as the shell's paths are.
std::string resolve_scene_file(const ConfigNode& node, const std::string& scene, const std::filesystem::path& config_file) {
  const bool from_command_line = !node.location().origin.empty();
  const std::filesystem::path path =
      from_command_line ? std::filesystem::path(scene) : (config_file.parent_path() / scene).lexically_normal();
  if (const std::optional<std::string> problem = input_file_problem(path))
    node.fail("scene file '" + scene + "' " + *problem);
  return path.string();
}

std::string read_scene(const ConfigNode& node, std::span<const std::string> scene_names,
                       const std::filesystem::path& config_file) {
  const std::string scene = read_name(node);
  if (std::find(scene_names.begin(), scene_names.end(), scene) != scene_names.end()) return scene;
  if (scene_file_kind(scene)) return resolve_scene_file(node, scene, config_file);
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
  if (glm::length(forward) == 0.0f) {
    const std::optional<ConfigNode> target = camera_node.find("target");
    (target ? *target : camera_node).fail("camera.target must differ from camera.eye");
  }
  if (glm::length(glm::cross(forward, camera.up)) == 0.0f) {
    const std::optional<ConfigNode> up = camera_node.find("up");
    (up ? *up : camera_node).fail("camera.up must be non-zero and not parallel to the view direction");
  }
}

const Viewpoint& find_view(const ConfigNode& node, std::span<const Viewpoint> views, const std::string& scene) {
  const std::string name = read_name(node);
  std::vector<std::string_view> known;
  for (const Viewpoint& view : views) {
    if (view.name == name) return view;
    known.push_back(view.name);
  }
  if (views.empty()) node.fail("scene '" + scene + "' has no views; give camera.eye, camera.target and camera.fov_y_deg");
  node.fail("unknown view '" + name + "' of scene '" + scene + "'" + did_you_mean(name, known) + "; its views are " +
            list_names(known));
}

// A camera key's value: the config's if it gives one, else the view's; without a view the key is
// required.
template <class T, class Read>
T camera_value(const ConfigNode& node, std::string_view key, const std::optional<Pose>& view, T Pose::*member, Read read) {
  if (const std::optional<ConfigNode> given = node.find(key)) return read(*given);
  if (view) return (*view).*member;
  return read(node.at(key));
}

CameraConfig read_camera_keys(const ConfigNode& node, const std::optional<Pose>& view) {
  CameraConfig camera;
  camera.eye = camera_value(node, "eye", view, &Pose::eye, read_vec3);
  camera.target = camera_value(node, "target", view, &Pose::target, read_vec3);
  if (const std::optional<ConfigNode> up = node.find("up")) camera.up = read_vec3(*up);
  camera.fov_y_deg = camera_value(node, "fov_y_deg", view, &Pose::fov_y_deg, read_fov);
  if (const std::optional<ConfigNode> jitter = node.find("jitter_px")) camera.jitter_px = read_vec2(*jitter, kJitter);
  read_depth_range(node, camera);
  check_view_direction(node, camera);
  return camera;
}

// The camera starts from a view of the scene: camera.view, or else the scene's first view; the keys
// the config gives replace the view's values. Without a view, the camera and its eye, target and
// fov_y_deg are required.
CameraConfig read_camera(const ConfigNode& root, const std::string& scene) {
  const std::vector<Viewpoint> views = scene_views(scene);
  const std::optional<ConfigNode> node = root.find("camera");
  if (!node) {
    if (views.empty()) root.at("camera");  // fails: without a view the camera is required
    return views.front().pose.camera();
  }
  node->expect_keys({"view", "eye", "target", "up", "fov_y_deg", "near", "far", "jitter_px"});
  std::optional<Pose> pose;
  if (!views.empty()) pose = views.front().pose;
  if (const std::optional<ConfigNode> view = node->find("view")) pose = find_view(*view, views, scene).pose;
  return read_camera_keys(*node, pose);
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
  if (root.find("series") && !root.find("passes"))
    root.fail("this is a sweep file (it has 'series:'), not a pipeline: run it with `aolab bench " +
              root.location().file + "`");
  root.expect_keys({"output", "scene", "camera", "passes"});
  PipelineConfig config;
  read_output(root.at("output"), config);
  if (const std::optional<ConfigNode> scene = root.find("scene"))
    config.scene = read_scene(*scene, scene_names, root.location().file);
  config.camera = read_camera(root, config.scene);
  config.passes = read_passes(root.at("passes"), plugins);
  return config;
}

}  // namespace

PipelineConfig load_pipeline(const std::filesystem::path& file, std::span<const std::string> overrides,
                             const PluginRegistry& plugins, std::span<const std::string> scene_names) {
  SourceMap sources(file);
  YAML::Node tree = read_yaml_file(file, sources);
  ConfigNode(tree, sources).expect_map();  // before overrides, which write into the map
  apply_overrides(tree, overrides, sources);
  PipelineConfig config = read_pipeline(ConfigNode(tree, sources), plugins, scene_names);
  config.file = file;
  check_wiring(config);
  return config;
}

}  // namespace aolab
