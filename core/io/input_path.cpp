#include "io/input_path.hpp"

namespace aolab {

namespace fs = std::filesystem;

std::optional<std::string> input_file_problem(const fs::path& file) {
  std::error_code error;
  const fs::file_status status = fs::status(file, error);
  if (fs::is_regular_file(status)) return std::nullopt;
  if (!fs::exists(status)) return "not found: no file " + file.string();
  if (fs::is_directory(status)) return "cannot be read: " + file.string() + " is a directory, not a file";
  return "cannot be read: " + file.string() + " is not a regular file (a FIFO, socket or device)";
}

}  // namespace aolab
