// Checks on where output goes, made before the work whose results would land there.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace aolab {

// Creates `folder` if missing and tries a file in it; the reason it cannot take files
// ("Not a directory", "Read-only file system", ...), or nothing when it can.
std::optional<std::string> folder_problem(const std::filesystem::path& folder);

// The same for a file to be (over)written: its folder's problem, or that it is a directory.
std::optional<std::string> file_problem(const std::filesystem::path& file);

// Writes `bytes` as the whole of `file`; throws std::runtime_error "<file>: cannot write: <reason>".
void write_whole_file(const std::filesystem::path& file, std::string_view bytes);

}  // namespace aolab
