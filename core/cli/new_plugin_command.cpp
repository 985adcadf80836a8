#include "cli/argument_reader.hpp"
#include "cli/commands.hpp"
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

}  // namespace

int new_plugin_command(std::span<const std::string> args) {
  std::string id;
  fs::path folder;
  SkeletonKind kind = SkeletonKind::Fullscreen;
  ArgumentReader reader(args);
  while (!reader.done()) {
    const std::string& arg = reader.next();
    if (arg == "--dir") folder = reader.value_of(arg);
    else if (arg == "--kind") kind = parse_kind(reader.value_of(arg));
    else if (arg.starts_with("-")) throw UsageError("unknown option '" + arg + "' for 'new-plugin'");
    else if (id.empty()) id = arg;
    else throw UsageError("new-plugin takes one NAME, got '" + id + "' and '" + arg + "'");
  }
  if (id.empty()) throw UsageError("usage: aolab new-plugin NAME [--dir DIR] [--kind fullscreen|multipass]");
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

}  // namespace aolab
