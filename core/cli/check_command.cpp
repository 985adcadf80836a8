#include "check/conformance.hpp"
#include "cli/commands.hpp"
#include "cli/pipeline_options.hpp"
#include "cli/usage_error.hpp"
#include "gl/context.hpp"

#include <iomanip>
#include <iostream>

namespace aolab {

int check_command(std::span<const std::string> args) {
  if (args.empty()) throw UsageError("usage: aolab check PLUGIN...");
  const PluginRegistry plugins = load_plugins_or_warn();
  std::vector<const PluginDescriptor*> checked;
  for (const std::string& id : args) {
    const PluginDescriptor* plugin = plugins.find(id);
    if (!plugin) throw UsageError("unknown plugin '" + id + "' (`aolab plugins --paths` shows where plugins are looked for)");
    checked.push_back(plugin);
  }
  std::unique_ptr<GlContext> context = create_context(ContextRequest{}, 64, 64);
  int failures = 0;
  for (const PluginDescriptor* plugin : checked) {
    for (const CheckResult& result : check_technique(plugins, *plugin)) {
      std::cout << (result.passed ? "ok    " : "FAIL  ") << plugin->id << ": " << std::left << std::setw(42)
                << result.name << " " << result.measured << "\n";
      failures += result.passed ? 0 : 1;
    }
  }
  std::cout << (failures ? std::to_string(failures) + " check(s) failed" : "every check passed") << "\n";
  return failures ? 1 : 0;
}

}  // namespace aolab
