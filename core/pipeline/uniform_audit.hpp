// Mistakes a plugin author cannot see in the image: a declared parameter that neither the plugin's
// code reads nor any shader of its pass declares as u_<id>, and a u_* uniform that no parameter,
// input, texture or host value sets (a typo such as u_raduis leaves it 0, and AO at exactly 1). The
// shader files are scanned as written, includes too: the GL optimiser drops unused uniforms, so
// active-uniform queries cannot tell.
#pragma once

#include "plugin/param_reads.hpp"
#include "shader/program_cache.hpp"

#include <aolab/plugin.hpp>

#include <map>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace aolab {

class UniformAudit {
 public:
  // A draw of `program` for pass `pass`, whose parameters belong to `plugin`, that set `names`.
  void record_draw(const std::string& pass, const PluginDescriptor& plugin, ProgramId program,
                   const std::vector<std::string>& names);
  // The parameters of `plugin` its code read (ParamValues::index_of) while a ParamReadScope was open.
  ParamReads& param_reads() { return param_reads_; }

  // One line per problem found in the draws recorded so far.
  std::vector<std::string> problems(ProgramCache& programs) const;

 private:
  // Per pass rather than per program: variants of one shader (a define that enables a branch) declare
  // the same uniforms, and only the variant that uses them gets them set.
  struct PassUse {
    std::set<ProgramId> programs;
    std::set<std::string> set_names;
  };
  std::map<std::pair<std::string, const PluginDescriptor*>, PassUse> passes_;
  ParamReads param_reads_;
};

}  // namespace aolab
