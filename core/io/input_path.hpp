// Checks on a file about to be read, so that a directory or a FIFO is refused rather than read.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace aolab {

// Why `file` cannot be read as a regular file ("not found: no file F", "cannot be read: F is a
// directory, not a file", or that it is a FIFO, socket or device), or nothing when it can.
std::optional<std::string> input_file_problem(const std::filesystem::path& file);

}  // namespace aolab
