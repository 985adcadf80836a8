// The parameters a plugin's code reads: while a ParamReadScope is open, ParamValues::index_of notes
// each parameter it finds, so that the uniform audit can tell a parameter the code reads from one
// that reaches nothing.
#pragma once

#include <aolab/plugin.hpp>

#include <set>
#include <string>
#include <string_view>
#include <utility>

namespace aolab {

using ParamReads = std::set<std::pair<const PluginDescriptor*, std::string>>;

// While one is alive, ParamValues::index_of notes each parameter it finds in `reads`.
class ParamReadScope {
 public:
  explicit ParamReadScope(ParamReads& reads);
  ~ParamReadScope();
  ParamReadScope(const ParamReadScope&) = delete;
  ParamReadScope& operator=(const ParamReadScope&) = delete;

 private:
  ParamReads* previous_;
};

void note_param_read(const PluginDescriptor& plugin, std::string_view id);

}  // namespace aolab
