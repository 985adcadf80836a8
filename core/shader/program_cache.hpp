// GL programs built from shader files on the search path, one per vertex + fragment + defines, and
// rebuilt in place when their files change. Needs a current GL context.
#pragma once

#include "shader/shader_search_path.hpp"
#include "shader/shader_source.hpp"

#include <aolab/host.hpp>
#include <glad/gl.h>

#include <filesystem>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace aolab {

class ProgramCache {
 public:
  explicit ProgramCache(ShaderSearchPath paths);
  ~ProgramCache();
  ProgramCache(const ProgramCache&) = delete;
  ProgramCache& operator=(const ProgramCache&) = delete;

  // Compiles (or returns the cached) program; `defines` reach both stages as `#define` lines.
  // Throws ShaderError when a stage does not compile or link, std::runtime_error when a file is not
  // on the search path.
  ProgramId get(std::string_view vertex_path, std::string_view fragment_path, std::vector<std::string> defines = {});

  // The program with `id`'s fragment shader and defines, another vertex shader and one more define.
  ProgramId variant(ProgramId id, std::string_view vertex_path, std::string define);
  // Whether the program read `file` (a path on the search path, e.g. "common/foveation.glsl").
  bool reads(ProgramId id, std::string_view file) const;

  GLuint gl_program(ProgramId id) const;
  // Every file the program was last built from, includes too.
  const std::vector<std::filesystem::path>& files(ProgramId id) const;
  // Every file any program read when it was last built or tried, each once: what to watch.
  std::vector<std::filesystem::path> all_files() const;

  struct ReloadResult {
    std::vector<ProgramId> rebuilt;
    std::vector<std::string> errors;  // "file:line: message" first
  };
  // Rebuilds every program one of whose files changed content since it was last built or tried. A
  // failed rebuild keeps the last good GL program and is tried again once a file changes again.
  ReloadResult reload_changed();

  // -1 for a uniform the program does not use. Cached; a rebuild clears the cache.
  int uniform_location(ProgramId id, const std::string& name);

 private:
  struct Program {
    std::string vertex_path;
    std::string fragment_path;
    std::vector<std::string> defines;
    GLuint gl = 0;
    std::vector<std::filesystem::path> files;
    std::vector<ShaderFile> seen;  // each file as the last build, good or failed, read it
    std::unordered_map<std::string, int> uniforms;
  };

  void build(Program& program);
  Program& program(ProgramId id);
  const Program& program(ProgramId id) const;

  ShaderSearchPath paths_;
  std::vector<Program> programs_;  // ProgramId = index + 1, so that 0 is never a program
  std::unordered_map<std::string, ProgramId> ids_;
};

}  // namespace aolab
