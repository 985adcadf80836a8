#include "plugin/param_reads.hpp"

namespace aolab {
namespace {

thread_local ParamReads* active_reads = nullptr;

}  // namespace

ParamReadScope::ParamReadScope(ParamReads& reads) : previous_(std::exchange(active_reads, &reads)) {}

ParamReadScope::~ParamReadScope() { active_reads = previous_; }

void note_param_read(const PluginDescriptor& plugin, std::string_view id) {
  if (active_reads) active_reads->emplace(&plugin, std::string(id));
}

}  // namespace aolab
