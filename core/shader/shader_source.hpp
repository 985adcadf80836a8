// GLSL source assembled from a file and its #include "..." files, with #line directives that let a
// driver's messages be mapped back to the file and line they came from.
#pragma once

#include "shader/shader_search_path.hpp"

#include <cstddef>
#include <filesystem>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace aolab {

struct ShaderFile {
  std::filesystem::path path;
  std::optional<std::size_t> content_hash;  // of the text that was read; empty when unreadable
};

struct ShaderSource {
  std::string text;
  // Index = the GLSL source-string number of the file in #line directives; the top file is 0.
  std::vector<ShaderFile> files;

  // Rewrites the driver's "0:12(5): error: ..." (Mesa) and "0(12) : error C1008: ..." (NVIDIA)
  // lines as "<file>:12: error: ..."; other lines pass unchanged. No newline at the end.
  std::string map_log(std::string_view driver_log) const;
};

// A shader that cannot be built. what() is "file:line: message" first, then any further messages.
class ShaderError : public std::runtime_error {
 public:
  ShaderError(const std::string& message, std::vector<ShaderFile> files)
      : std::runtime_error(message), files_(std::move(files)) {}
  // The files read before the failure, as far as it got.
  const std::vector<ShaderFile>& files() const { return files_; }

 private:
  std::vector<ShaderFile> files_;
};

// The top file's #version line stays first, followed by `#define <define>` for each define. Includes
// resolve relative to the including file's folder first, then through `paths`; each file is included
// once. Throws ShaderError for a missing or malformed include and for an include cycle.
ShaderSource expand_shader(const std::filesystem::path& file, const ShaderSearchPath& paths,
                           std::span<const std::string> defines = {});

std::optional<std::size_t> file_content_hash(const std::filesystem::path& file);

}  // namespace aolab
