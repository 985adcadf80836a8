#include "shader/program_cache.hpp"

#include <algorithm>
#include <map>
#include <optional>

namespace aolab {
namespace {

// The info log of a shader or a program object, read through the matching pair of getters.
std::string info_log(GLuint object, PFNGLGETSHADERIVPROC get_parameter, PFNGLGETSHADERINFOLOGPROC get_log) {
  GLint length = 0;
  get_parameter(object, GL_INFO_LOG_LENGTH, &length);
  std::string log(std::max(length, 1), '\0');
  GLsizei written = 0;
  get_log(object, static_cast<GLsizei>(log.size()), &written, log.data());
  log.resize(written);
  return log;
}

std::string shader_log(GLuint shader) { return info_log(shader, glGetShaderiv, glGetShaderInfoLog); }
std::string program_log(GLuint program) { return info_log(program, glGetProgramiv, glGetProgramInfoLog); }

class ShaderObject {
 public:
  // `program_files` are all the files of the program, for the error to carry.
  ShaderObject(GLenum stage, const ShaderSource& source, const std::vector<ShaderFile>& program_files)
      : id_(glCreateShader(stage)) {
    const char* text = source.text.c_str();
    glShaderSource(id_, 1, &text, nullptr);
    glCompileShader(id_);
    GLint compiled = GL_FALSE;
    glGetShaderiv(id_, GL_COMPILE_STATUS, &compiled);
    if (compiled) return;
    std::string log = source.map_log(shader_log(id_));
    glDeleteShader(id_);
    if (log.empty()) log = source.files.front().path.string() + ": does not compile (the driver gave no log)";
    throw ShaderError(log, program_files);
  }
  ~ShaderObject() { glDeleteShader(id_); }
  ShaderObject(const ShaderObject&) = delete;
  ShaderObject& operator=(const ShaderObject&) = delete;

  GLuint id() const { return id_; }

 private:
  GLuint id_;
};

GLuint link_program(const ShaderObject& vertex, const ShaderObject& fragment, const std::string& name,
                    const std::vector<ShaderFile>& files) {
  const GLuint program = glCreateProgram();
  glAttachShader(program, vertex.id());
  glAttachShader(program, fragment.id());
  glLinkProgram(program);
  glDetachShader(program, vertex.id());
  glDetachShader(program, fragment.id());
  GLint linked = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &linked);
  if (linked) return program;
  const std::string log = program_log(program);
  glDeleteProgram(program);
  throw ShaderError(name + ": does not link\n" + log, files);
}

void add_file(std::vector<ShaderFile>& files, const ShaderFile& file) {
  const auto known = std::find_if(files.begin(), files.end(), [&](const ShaderFile& f) { return f.path == file.path; });
  if (known == files.end())
    files.push_back(file);
  else
    *known = file;
}

// Each file's current content hash, read at most once per reload however many programs share it.
class CurrentHashes {
 public:
  std::optional<std::size_t> of(const std::filesystem::path& file) {
    const auto [entry, inserted] = hashes_.try_emplace(file);
    if (inserted) entry->second = file_content_hash(file);
    return entry->second;
  }

  bool differ_from(const std::vector<ShaderFile>& seen) {
    return std::any_of(seen.begin(), seen.end(), [this](const ShaderFile& f) { return of(f.path) != f.content_hash; });
  }

 private:
  std::map<std::filesystem::path, std::optional<std::size_t>> hashes_;
};

// After a failed build every file counts as seen in its present state, so the build is tried again
// only once something changes again, the broken file's fix included.
void mark_seen(std::vector<ShaderFile>& seen, const std::vector<ShaderFile>& read, CurrentHashes& current) {
  for (ShaderFile& file : seen) file.content_hash = current.of(file.path);
  for (const ShaderFile& file : read) add_file(seen, file);
}

std::string cache_key(std::string_view vertex_path, std::string_view fragment_path,
                      const std::vector<std::string>& defines) {
  std::string key = std::string(vertex_path) + '\n' + std::string(fragment_path);
  for (const std::string& define : defines) key += '\n' + define;
  return key;
}

}  // namespace

ProgramCache::ProgramCache(ShaderSearchPath paths) : paths_(std::move(paths)) {}

ProgramCache::~ProgramCache() {
  for (const Program& program : programs_) glDeleteProgram(program.gl);
}

ProgramId ProgramCache::get(std::string_view vertex_path, std::string_view fragment_path,
                            std::vector<std::string> defines) {
  std::string key = cache_key(vertex_path, fragment_path, defines);
  if (const auto known = ids_.find(key); known != ids_.end()) return known->second;
  Program program;
  program.vertex_path = vertex_path;
  program.fragment_path = fragment_path;
  program.defines = std::move(defines);
  build(program);
  programs_.push_back(std::move(program));
  const auto id = static_cast<ProgramId>(programs_.size());
  ids_.emplace(std::move(key), id);
  return id;
}

ProgramId ProgramCache::variant(ProgramId id, std::string_view vertex_path, std::string define) {
  const std::string fragment_path = program(id).fragment_path;  // get() may move the programs
  std::vector<std::string> defines = program(id).defines;
  defines.push_back(std::move(define));
  return get(vertex_path, fragment_path, std::move(defines));
}

bool ProgramCache::reads(ProgramId id, std::string_view file) const {
  const std::string tail = "/" + std::string(file);
  return std::any_of(program(id).files.begin(), program(id).files.end(),
                     [&](const std::filesystem::path& read) { return read.generic_string().ends_with(tail); });
}

GLuint ProgramCache::gl_program(ProgramId id) const { return program(id).gl; }

const std::vector<std::filesystem::path>& ProgramCache::files(ProgramId id) const { return program(id).files; }

std::vector<std::filesystem::path> ProgramCache::all_files() const {
  std::vector<std::filesystem::path> all;
  for (const Program& program : programs_)
    for (const ShaderFile& file : program.seen)
      if (std::find(all.begin(), all.end(), file.path) == all.end()) all.push_back(file.path);
  return all;
}

ProgramCache::ReloadResult ProgramCache::reload_changed() {
  ReloadResult result;
  CurrentHashes current;
  for (std::size_t index = 0; index < programs_.size(); ++index) {
    Program& program = programs_[index];
    if (!current.differ_from(program.seen)) continue;
    try {
      build(program);
      result.rebuilt.push_back(static_cast<ProgramId>(index + 1));
    } catch (const ShaderError& error) {
      mark_seen(program.seen, error.files(), current);
      result.errors.push_back(error.what());
    } catch (const std::runtime_error& error) {  // a shader file is gone from the search path
      mark_seen(program.seen, {}, current);
      result.errors.push_back(error.what());
    }
  }
  return result;
}

int ProgramCache::uniform_location(ProgramId id, const std::string& name) {
  Program& entry = program(id);
  const auto [location, inserted] = entry.uniforms.try_emplace(name, -1);
  if (inserted) location->second = glGetUniformLocation(entry.gl, name.c_str());
  return location->second;
}

// Leaves `program` as it was unless the new GL program compiles and links.
void ProgramCache::build(Program& program) {
  const ShaderSource vertex = expand_shader(paths_.resolve(program.vertex_path), paths_, program.defines);
  const ShaderSource fragment = expand_shader(paths_.resolve(program.fragment_path), paths_, program.defines);
  std::vector<ShaderFile> files = vertex.files;
  for (const ShaderFile& file : fragment.files) add_file(files, file);

  const ShaderObject vertex_shader(GL_VERTEX_SHADER, vertex, files);
  const ShaderObject fragment_shader(GL_FRAGMENT_SHADER, fragment, files);
  const GLuint linked = link_program(vertex_shader, fragment_shader,
                                     program.vertex_path + " + " + program.fragment_path, files);

  glDeleteProgram(program.gl);
  program.gl = linked;
  program.files.clear();
  for (const ShaderFile& file : files) program.files.push_back(file.path);
  program.seen = std::move(files);
  program.uniforms.clear();
}

ProgramCache::Program& ProgramCache::program(ProgramId id) { return programs_.at(id - 1); }

const ProgramCache::Program& ProgramCache::program(ProgramId id) const { return programs_.at(id - 1); }

}  // namespace aolab
