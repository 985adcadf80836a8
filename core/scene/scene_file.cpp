#include "scene/scene_file.hpp"

#include "io/config_node.hpp"
#include "io/config_values.hpp"
#include "io/did_you_mean.hpp"
#include "io/input_path.hpp"
#include "io/yaml_file.hpp"
#include "scene/mesh_ops.hpp"
#include "scene/primitives.hpp"
#include "scene/scene_loader.hpp"

#include <glm/geometric.hpp>

#include <string_view>

namespace aolab {
namespace {

namespace fs = std::filesystem;

constexpr NumberRange kLength{0.001, 10000, "m"};
constexpr NumberRange kFov{1, 179, "degrees"};
constexpr NumberRange kColour{0, 1, ""};

float read_length(const ConfigNode& node) { return static_cast<float>(read_number(node, kLength)); }

int read_count(const ConfigNode& node, double minimum, double maximum) {
  return static_cast<int>(read_integer(node, {minimum, maximum, ""}));
}

// The elements of a list of `count` numbers.
std::vector<ConfigNode> number_list(const ConfigNode& node, std::size_t count) {
  const std::vector<ConfigNode> elements = node.yaml().IsSequence() ? node.elements() : std::vector<ConfigNode>{};
  if (elements.size() != count)
    node.fail(node.key() + " must be a list of " + std::to_string(count) + " numbers, got " + node.describe());
  return elements;
}

glm::vec2 read_size2(const ConfigNode& node) {
  const std::vector<ConfigNode> sizes = number_list(node, 2);
  return {read_length(sizes[0]), read_length(sizes[1])};
}

glm::vec3 read_size3(const ConfigNode& node) {
  const std::vector<ConfigNode> sizes = number_list(node, 3);
  return {read_length(sizes[0]), read_length(sizes[1]), read_length(sizes[2])};
}

int optional_count(const ConfigNode& node, std::string_view key, int fallback) {
  const std::optional<ConfigNode> found = node.find(key);
  return found ? read_count(*found, 3, 1024) : fallback;
}

Mesh read_plane(const ConfigNode& node) {
  node.expect_keys({"shape", "name", "translate", "rotate_deg", "scale", "colour", "size"});
  return make_plane(read_size2(node.at("size")));
}

Mesh read_box(const ConfigNode& node) {
  node.expect_keys({"shape", "name", "translate", "rotate_deg", "scale", "colour", "size"});
  return make_box(read_size3(node.at("size")));
}

Mesh read_prism(const ConfigNode& node) {
  node.expect_keys({"shape", "name", "translate", "rotate_deg", "scale", "colour", "size"});
  return make_prism(read_size3(node.at("size")));
}

Mesh read_sphere(const ConfigNode& node) {
  node.expect_keys({"shape", "name", "translate", "rotate_deg", "scale", "colour", "radius", "rings"});
  return make_sphere(read_length(node.at("radius")), optional_count(node, "rings", 24));
}

Mesh read_cylinder(const ConfigNode& node) {
  node.expect_keys({"shape", "name", "translate", "rotate_deg", "scale", "colour", "radius", "height", "segments"});
  return make_cylinder(read_length(node.at("radius")), read_length(node.at("height")), optional_count(node, "segments", 32));
}

Mesh read_torus(const ConfigNode& node) {
  node.expect_keys({"shape", "name", "translate", "rotate_deg", "scale", "colour", "radius", "tube_radius", "segments", "sides"});
  return make_torus(read_length(node.at("radius")), read_length(node.at("tube_radius")), optional_count(node, "segments", 48),
                    optional_count(node, "sides", 16));
}

struct Shape {
  std::string_view name;
  Mesh (*read)(const ConfigNode& instance);
};

constexpr Shape kShapes[] = {{"plane", read_plane},       {"box", read_box},     {"sphere", read_sphere},
                             {"cylinder", read_cylinder}, {"prism", read_prism}, {"torus", read_torus}};

const Shape& read_shape(const ConfigNode& node) {
  const std::string name = read_name(node);
  std::vector<std::string_view> names;
  for (const Shape& shape : kShapes) {
    if (shape.name == name) return shape;
    names.push_back(shape.name);
  }
  node.fail("unknown shape '" + name + "'" + did_you_mean(name, names) + "; the shapes are " + list_names(names));
}

glm::vec3 read_scale(const ConfigNode& node) {
  if (node.yaml().IsSequence()) return read_size3(node);
  return glm::vec3(static_cast<float>(read_number(node, {0.001, 1000, ""})));
}

glm::mat4 read_transform(const ConfigNode& node) {
  const std::optional<ConfigNode> translate = node.find("translate");
  const std::optional<ConfigNode> rotate = node.find("rotate_deg");
  const std::optional<ConfigNode> scale = node.find("scale");
  return placement(translate ? read_vec3(*translate) : glm::vec3(0), rotate ? read_vec3(*rotate) : glm::vec3(0),
                   scale ? read_scale(*scale) : glm::vec3(1));
}

glm::vec3 read_colour(const ConfigNode& node) {
  const std::vector<ConfigNode> channels = number_list(node, 3);
  auto channel = [&](std::size_t i) { return static_cast<float>(read_number(channels[i], kColour)); };
  return {channel(0), channel(1), channel(2)};
}

// A model file named by an instance, relative to the scene file.
fs::path read_model_path(const ConfigNode& node, const fs::path& scene_file) {
  const std::string name = read_name(node);
  const fs::path path = (scene_file.parent_path() / name).lexically_normal();
  const std::optional<SceneFileKind> kind = scene_file_kind(path);
  if (!kind || *kind == SceneFileKind::SceneYaml)
    node.fail(node.key() + " '" + name + "' must be a .gltf, .glb or .obj file");
  if (const std::optional<std::string> problem = input_file_problem(path))
    node.fail(node.key() + " '" + name + "' " + *problem);
  return path;
}

struct ModelInstance {
  fs::path file;
  std::string name;
  glm::mat4 transform;
};

// The instances: primitives built at once (they are small), model files recorded to load later.
struct Instances {
  std::vector<Mesh> primitives;
  std::vector<ModelInstance> models;

  std::vector<Mesh> build() const {
    std::vector<Mesh> meshes = primitives;
    for (const ModelInstance& model : models)
      for (const Mesh& mesh : load_model_file(model.file))
        meshes.push_back(placed(model.name + "/" + mesh.name, mesh.albedo, mesh, model.transform));
    return meshes;
  }
};

void read_instance(const ConfigNode& node, const fs::path& scene_file, Instances& instances) {
  const std::optional<ConfigNode> name = node.find("name");
  if (const std::optional<ConfigNode> file = node.find("file")) {
    node.expect_keys({"file", "name", "translate", "rotate_deg", "scale"});
    const fs::path path = read_model_path(*file, scene_file);
    instances.models.push_back({path, name ? read_name(*name) : path.stem().string(), read_transform(node)});
    return;
  }
  const Shape& shape = read_shape(node.at("shape"));
  const Mesh mesh = shape.read(node);
  const std::optional<ConfigNode> colour = node.find("colour");
  const std::string fallback_name = std::string(shape.name) + "_" + std::to_string(instances.primitives.size() + 1);
  instances.primitives.push_back(placed(name ? read_name(*name) : fallback_name, colour ? read_colour(*colour) : Mesh{}.albedo,
                                        mesh, read_transform(node)));
}

Pose read_pose(const ConfigNode& node) {
  node.expect_keys({"eye", "target", "fov_y_deg"});
  const Pose pose{read_vec3(node.at("eye")), read_vec3(node.at("target")),
                  static_cast<float>(read_number(node.at("fov_y_deg"), kFov))};
  const glm::vec3 forward = pose.target - pose.eye;
  if (forward == glm::vec3(0)) node.at("target").fail(node.key() + ".target must differ from " + node.key() + ".eye");
  if (forward.x == 0 && forward.z == 0)
    node.at("target").fail(node.key() + ".target must not be straight above or below the eye: the camera's up is +y");
  return pose;
}

OrbitPath read_orbit(const ConfigNode& node, float fov_y_deg) {
  node.expect_keys({"center", "radius", "height", "start_deg", "sweep_deg"});
  const std::optional<ConfigNode> start = node.find("start_deg");
  const std::optional<ConfigNode> sweep = node.find("sweep_deg");
  return {read_vec3(node.at("center")), read_length(node.at("radius")), static_cast<float>(read_number(node.at("height"))),
          start ? static_cast<float>(read_number(*start)) : 0.0f, sweep ? static_cast<float>(read_number(*sweep)) : 360.0f,
          fov_y_deg};
}

CameraPath read_path(const std::string& name, const ConfigNode& node) {
  if (const std::optional<ConfigNode> orbit = node.find("orbit")) {
    node.expect_keys({"orbit", "fov_y_deg", "frames"});
    const float fov = static_cast<float>(read_number(node.at("fov_y_deg"), kFov));
    return {name, read_count(node.at("frames"), 1, 1e6), read_orbit(*orbit, fov)};
  }
  node.expect_keys({"keys", "frames"});
  const std::vector<ConfigNode> elements = node.at("keys").elements();
  if (elements.size() < 2) node.at("keys").fail(node.key() + ".keys must list at least 2 poses");
  KeyframePath keys;
  for (const ConfigNode& element : elements) keys.keys.push_back(read_pose(element));
  return {name, read_count(node.at("frames"), 2, 1e6), keys};
}

}  // namespace

SceneDefinition read_scene_file(const fs::path& file) {
  const SourceMap sources(file);
  const YAML::Node tree = read_yaml_file(file, sources);
  const ConfigNode root(tree, sources);
  root.expect_keys({"instances", "views", "paths"});
  SceneDefinition scene{file.stem().string(), "scene file " + file.string(), {}, {}, {}};
  Instances instances;
  const std::vector<ConfigNode> elements = root.at("instances").elements();
  if (elements.empty()) root.at("instances").fail("instances must list at least one instance");
  for (const ConfigNode& element : elements) read_instance(element, file, instances);
  if (const std::optional<ConfigNode> views = root.find("views"))
    for (const ConfigNode::Entry& entry : views->entries()) scene.views.push_back({entry.name, read_pose(entry.value)});
  if (const std::optional<ConfigNode> paths = root.find("paths"))
    for (const ConfigNode::Entry& entry : paths->entries()) scene.paths.push_back(read_path(entry.name, entry.value));
  scene.geometry = [instances = std::move(instances)] { return instances.build(); };
  return scene;
}

}  // namespace aolab
