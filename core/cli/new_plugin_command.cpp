#include "cli/commands.hpp"
#include "cli/command_line.hpp"
#include "cli/plugin_skeleton.hpp"
#include "cli/usage_error.hpp"
#include "io/output_path.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <iostream>

namespace aolab {

namespace {

namespace fs = std::filesystem;

// A plugin id names a library, a shader folder and config keys: lower-case letters, digits, '_'.
bool valid_plugin_id(const std::string& id) {
  return !id.empty() && std::islower(static_cast<unsigned char>(id[0])) &&
         std::all_of(id.begin(), id.end(), [](char c) {
           return std::islower(static_cast<unsigned char>(c)) || std::isdigit(static_cast<unsigned char>(c)) || c == '_';
         });
}

SkeletonKind parse_kind(const std::string& text) {
  if (text == "fullscreen") return SkeletonKind::Fullscreen;
  if (text == "multipass") return SkeletonKind::Multipass;
  throw UsageError("--kind: expected fullscreen or multipass, got '" + text + "'");
}

struct NewPluginArgs {
  std::string id;
  fs::path folder;
  SkeletonKind kind = SkeletonKind::Fullscreen;
};

void declare_new_plugin_options(CLI::App& command, NewPluginArgs& args) {
  command.add_option("name", args.id, "the plugin's id: lower-case letters, digits and '_', starting with a letter")
      ->type_name("NAME")
      ->required();
  add_path(command, "--dir", "DIR", args.folder, "where the files go (default ./NAME)");
  add_parsed<SkeletonKind>(command, "--kind", "K", args.kind, parse_kind,
                           "fullscreen (one pass) or multipass (an estimate and a depth-aware blur)")
      ->default_str("fullscreen");
}

int new_plugin_command(NewPluginArgs& args) {
  const std::string& id = args.id;
  const SkeletonKind kind = args.kind;
  fs::path& folder = args.folder;
  if (!valid_plugin_id(id))
    throw UsageError("plugin name '" + id + "': expected lower-case letters, digits and '_', starting with a letter");
  if (folder.empty()) folder = id;
  std::error_code error;
  if (fs::exists(folder, error) && !(fs::is_directory(folder, error) && fs::is_empty(folder, error)))
    throw UsageError(folder.string() + ": already exists and is not an empty folder; choose another --dir");
  if (const std::optional<std::string> problem = folder_problem(folder))
    throw UsageError(folder.string() + ": cannot write: " + *problem);

  for (const SkeletonFile& file : plugin_skeleton(id, kind)) write_whole_file(folder / file.name, file.text);
  std::cout << "wrote " << folder.string() << "/: CMakeLists.txt, " << id << ".cpp, " << id << ".frag"
            << (kind == SkeletonKind::Multipass ? ", " + id + "_blur.frag" : "") << ", " << id
            << ".yaml, README.md\n"
            << "next: cmake -S " << folder.string() << " -B " << (folder / "build").string()
            << " -DCMAKE_PREFIX_PATH=<aolab prefix> && cmake --build " << (folder / "build").string() << "\n";
  return 0;
}

}  // namespace

Command declare_new_plugin(CLI::App& aolab) {
  return declare_command<NewPluginArgs>(
      aolab, "new-plugin",
      "Writes a technique to build outside the aolab tree. The files are CMakeLists.txt (find_package(aolab), "
      "aolab_add_plugin), NAME.cpp, its shader (multipass: an estimate and a depth-aware blur), NAME.yaml and a README "
      "with the build-check-render loop. Built unchanged against an install, it passes `aolab check` and renders.",
      declare_new_plugin_options, new_plugin_command);
}

}  // namespace aolab
