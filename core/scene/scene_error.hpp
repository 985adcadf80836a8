// What loading a scene file throws: one line naming the file and what is wrong with it.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

namespace aolab {

class SceneError : public std::runtime_error {
 public:
  // what() reads "<file>: error: <message>", as config errors do.
  SceneError(const std::filesystem::path& file, const std::string& message)
      : std::runtime_error(file.string() + ": error: " + message) {}
};

}  // namespace aolab
