#include "pipeline/uniform_audit.hpp"

#include <fstream>
#include <regex>
#include <sstream>

namespace aolab {

namespace {

// Every `uniform <type> u_<name>` the files declare, with the file declaring it.
std::map<std::string, std::filesystem::path> declared_uniforms(const std::vector<std::filesystem::path>& files) {
  static const std::regex declaration(R"(uniform\s+\w+\s+(u_\w+))");
  std::map<std::string, std::filesystem::path> names;
  for (const std::filesystem::path& file : files) {
    std::stringstream text;
    text << std::ifstream(file).rdbuf();
    const std::string source = text.str();
    for (auto match = std::sregex_iterator(source.begin(), source.end(), declaration); match != std::sregex_iterator();
         ++match)
      names.emplace((*match)[1].str(), file);
  }
  return names;
}

// Whether some program of the pass uses `name`: a declaration that the preprocessor or the
// optimiser removed (a header included under a define the pass does not set) needs no value.
bool used_by_any(ProgramCache& programs, const std::set<ProgramId>& ids, const std::string& name) {
  for (ProgramId program : ids)
    if (programs.uniform_location(program, name) >= 0) return true;
  return false;
}

}  // namespace

void UniformAudit::record_draw(const std::string& pass, const PluginDescriptor& plugin, ProgramId program,
                               const std::vector<std::string>& names) {
  PassUse& use = passes_[{pass, &plugin}];
  use.programs.insert(program);
  use.set_names.insert(names.begin(), names.end());
}

std::vector<std::string> UniformAudit::problems(ProgramCache& programs) const {
  std::vector<std::string> lines;
  for (const auto& [key, use] : passes_) {
    const auto& [pass, plugin] = key;
    std::map<std::string, std::filesystem::path> declared_by_pass;
    for (ProgramId program : use.programs) declared_by_pass.merge(declared_uniforms(programs.files(program)));
    for (const auto& [name, file] : declared_by_pass)
      if (!use.set_names.count(name) && used_by_any(programs, use.programs, name))
        lines.push_back("pass '" + pass + "': uniform " + name + " in " + file.string() +
                        " is set by no parameter, input or host value of plugin " + plugin->id);
    for (std::uint32_t i = 0; i < plugin->param_count; ++i) {
      const std::string id = plugin->params[i].id;
      if (!declared_by_pass.count("u_" + id) && !param_reads_.count({plugin, id}))
        lines.push_back("pass '" + pass + "': parameter '" + id + "' of plugin " + plugin->id +
                        " reaches nothing: no shader declares u_" + id + " and the plugin's code never reads it");
    }
  }
  return lines;
}

}  // namespace aolab
