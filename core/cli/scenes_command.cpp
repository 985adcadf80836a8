#include "cli/commands.hpp"
#include "cli/usage_error.hpp"
#include "io/output_path.hpp"
#include "pipeline/json_writer.hpp"
#include "scene/builtin_scenes.hpp"
#include "scene/glb_writer.hpp"
#include "scene/scene_loader.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>

namespace aolab {

namespace {

// A built-in scene, built; or why it could not be (the bunny when its file is not installed).
struct Listing {
  const SceneDefinition* definition;
  std::optional<Scene> scene;
  std::string problem;
};

std::vector<Listing> build_all() {
  std::vector<Listing> listings;
  for (const SceneDefinition& definition : builtin_scenes()) {
    try {
      listings.push_back({&definition, definition.build(), ""});
    } catch (const std::runtime_error& error) {
      listings.push_back({&definition, std::nullopt, error.what()});
    }
  }
  return listings;
}

std::string vector_text(glm::vec3 v) {
  char text[64];
  std::snprintf(text, sizeof text, "[%g, %g, %g]", v.x, v.y, v.z);
  return text;
}

template <class Named>
std::string names_text(const std::vector<Named>& items) {
  std::string text;
  for (const Named& item : items) text += (text.empty() ? "" : ", ") + item.name;
  return text.empty() ? "-" : text;
}

void print_text(const std::vector<Listing>& listings) {
  std::printf("%-16s %9s  %-40s %-22s %s\n", "scene", "triangles", "bounds (m)", "views", "paths");
  for (const Listing& listing : listings) {
    const SceneDefinition& definition = *listing.definition;
    if (!listing.scene) {
      std::printf("%-16s %9s  %s\n", definition.name.c_str(), "-", listing.problem.c_str());
      continue;
    }
    const Bounds bounds = listing.scene->bounds();
    const std::string box = vector_text(bounds.min) + " to " + vector_text(bounds.max);
    std::printf("%-16s %9zu  %-40s %-22s %s\n", definition.name.c_str(), listing.scene->triangle_count(), box.c_str(),
                names_text(definition.views).c_str(), names_text(definition.paths).c_str());
  }
}

void write_pose(JsonWriter& json, const Pose& pose) {
  json.key("eye").numbers(glm::value_ptr(pose.eye), 3);
  json.key("target").numbers(glm::value_ptr(pose.target), 3);
  json.field("fov_y_deg", static_cast<double>(pose.fov_y_deg));
}

void write_scene(JsonWriter& json, const Listing& listing) {
  const SceneDefinition& definition = *listing.definition;
  json.begin_object().field("name", definition.name).field("summary", definition.summary);
  if (!listing.scene) {
    json.field("error", listing.problem).end_object();
    return;
  }
  const Bounds bounds = listing.scene->bounds();
  json.field("triangles", listing.scene->triangle_count()).key("bounds").begin_object();
  json.key("min").numbers(glm::value_ptr(bounds.min), 3);
  json.key("max").numbers(glm::value_ptr(bounds.max), 3);
  json.end_object().key("views").begin_array();
  for (const Viewpoint& view : definition.views) {
    json.begin_object().field("name", view.name);
    write_pose(json, view.pose);
    json.end_object();
  }
  json.end_array().key("paths").begin_array();
  for (const CameraPath& path : definition.paths)
    json.begin_object()
        .field("name", path.name)
        .field("kind", std::holds_alternative<OrbitPath>(path.motion) ? "orbit" : "keyframes")
        .field("frames", path.frames)
        .end_object();
  json.end_array().end_object();
}

void print_json(const std::vector<Listing>& listings) {
  JsonWriter json(std::cout);
  json.begin_array();
  for (const Listing& listing : listings) write_scene(json, listing);
  json.end_array();
}

int export_scene(const std::string& name, const std::string& file) {
  if (!find_builtin_scene(name) && !scene_file_kind(name))
    throw UsageError("unknown scene '" + name + "': give a built-in name (see 'aolab scenes') or a scene file");
  if (const std::optional<std::string> problem = file_problem(file))
    throw UsageError("cannot write '" + file + "': " + *problem);
  const Scene scene = load_scene(name);
  write_glb(scene, file);
  std::cout << "wrote " << file << ": " << scene.triangle_count() << " triangles in " << scene.meshes.size()
            << " meshes\n";
  return 0;
}

}  // namespace

int scenes_command(std::span<const std::string> args) {
  if (args.size() == 3 && args[0] == "--export") return export_scene(args[1], args[2]);
  if (args.size() > 1 || (args.size() == 1 && args[0] != "--json"))
    throw UsageError("usage: aolab scenes [--json] | aolab scenes --export SCENE FILE.glb");
  const std::vector<Listing> listings = build_all();
  if (args.empty())
    print_text(listings);
  else
    print_json(listings);
  return 0;
}

}  // namespace aolab
