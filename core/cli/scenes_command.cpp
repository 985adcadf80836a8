#include "cli/commands.hpp"
#include "cli/command_line.hpp"
#include "cli/usage_error.hpp"
#include "io/json.hpp"
#include "io/output_path.hpp"
#include "scene/builtin_scenes.hpp"
#include "scene/generated_scene.hpp"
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

Json view_json(const Viewpoint& view) {
  return {{"name", view.name},
          {"eye", json_numbers(glm::value_ptr(view.pose.eye), 3)},
          {"target", json_numbers(glm::value_ptr(view.pose.target), 3)},
          {"fov_y_deg", view.pose.fov_y_deg}};
}

Json path_json(const CameraPath& path) {
  return {{"name", path.name},
          {"kind", std::holds_alternative<OrbitPath>(path.motion) ? "orbit" : "keyframes"},
          {"frames", path.frames}};
}

Json scene_json(const Listing& listing) {
  const SceneDefinition& definition = *listing.definition;
  Json json = {{"name", definition.name}, {"summary", definition.summary}};
  if (!listing.scene) {
    json["error"] = listing.problem;
    return json;
  }
  const Bounds bounds = listing.scene->bounds();
  json["triangles"] = listing.scene->triangle_count();
  json["bounds"] = {{"min", json_numbers(glm::value_ptr(bounds.min), 3)},
                    {"max", json_numbers(glm::value_ptr(bounds.max), 3)}};
  json["views"] = Json::array();
  for (const Viewpoint& view : definition.views) json["views"].push_back(view_json(view));
  json["paths"] = Json::array();
  for (const CameraPath& path : definition.paths) json["paths"].push_back(path_json(path));
  return json;
}

void print_json(const std::vector<Listing>& listings) {
  Json json = Json::array();
  for (const Listing& listing : listings) json.push_back(scene_json(listing));
  std::cout << json_text(json);
}

void check_writable(const std::string& file) {
  if (const std::optional<std::string> problem = file_problem(file))
    throw UsageError("cannot write '" + file + "': " + *problem);
}

void write_scene(const Scene& scene, const std::string& file) {
  write_glb(scene, file);
  std::cout << "wrote " << file << ": " << scene.triangle_count() << " triangles in " << scene.meshes.size()
            << " meshes\n";
}

int export_scene(const std::string& name, const std::string& file) {
  if (!find_builtin_scene(name) && !scene_file_kind(name))
    throw UsageError("unknown scene '" + name + "': give a built-in name (see 'aolab scenes') or a scene file");
  check_writable(file);
  write_scene(load_scene(name), file);
  return 0;
}

// Four times the largest scene measured (docs/results.md): the 4 M one peaks under 1 GiB.
constexpr int kMaxGeneratedTriangles = 16'000'000;

int generate_scene(const std::string& triangles, const std::string& file) {
  const int count = parse_count("--generate", triangles, static_cast<int>(kMinGeneratedTriangles), kMaxGeneratedTriangles);
  if (std::filesystem::path(file).extension() != ".glb")
    throw UsageError("--generate writes binary glTF: give a FILE.glb, got '" + file + "'");
  check_writable(file);
  write_scene(make_generated_scene(static_cast<std::size_t>(count)), file);
  return 0;
}

// An option of two values; CLI11 would take one at the end of the command line.
void add_pair(CLI::App& command, const std::string& name, const std::string& placeholder,
              std::vector<std::string>& target, const std::string& help) {
  command
      .add_option_function<std::vector<std::string>>(
          name,
          [&target, name, placeholder](const std::vector<std::string>& values) {
            if (values.size() != 2) throw UsageError(name + " expects " + placeholder);
            target = values;
          },
          help)
      ->expected(2)
      ->type_name(placeholder);
}

struct ScenesArgs {
  bool json = false;
  std::vector<std::string> exported;   // SCENE FILE.glb
  std::vector<std::string> generated;  // TRIANGLES FILE.glb
};

void declare_scenes_options(CLI::App& command, ScenesArgs& args) {
  command.add_flag("--json", args.json, "prints the list as JSON");
  add_pair(command, "--export", "SCENE FILE.glb", args.exported,
           "writes any scene (a built-in name or a scene, glTF or OBJ file) as binary glTF");
  add_pair(command, "--generate", "TRIANGLES FILE.glb", args.generated,
           "writes a field of 64 tori on a floor of about TRIANGLES triangles (" + std::to_string(kMinGeneratedTriangles) +
               " to " + std::to_string(kMaxGeneratedTriangles) +
               "), the same file for the same count: for measuring how costs grow with triangles");
}

int scenes_command(const ScenesArgs& args, const CLI::App& command) {
  require_at_most_one(command, {"--json", "--export", "--generate"});
  if (!args.exported.empty()) return export_scene(args.exported[0], args.exported[1]);
  if (!args.generated.empty()) return generate_scene(args.generated[0], args.generated[1]);
  const std::vector<Listing> listings = build_all();
  if (args.json)
    print_json(listings);
  else
    print_text(listings);
  return 0;
}

}  // namespace

Command declare_scenes(CLI::App& aolab) {
  return declare_command<ScenesArgs>(
      aolab, "scenes", "Lists the built-in scenes with their triangle counts, bounds, views and camera paths.",
      declare_scenes_options, scenes_command);
}

}  // namespace aolab
