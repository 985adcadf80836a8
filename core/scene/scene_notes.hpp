// Notes about what a loader read but leaves out (animations, textures other than base colour...):
// printed to stderr once per file and kind, never an error.
#pragma once

#include <filesystem>
#include <string>

namespace aolab {

void note_ignored(const std::filesystem::path& file, const std::string& what);

}  // namespace aolab
