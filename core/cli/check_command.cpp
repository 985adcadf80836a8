#include "check/conformance.hpp"
#include "cli/commands.hpp"
#include "cli/command_line.hpp"
#include "cli/pipeline_options.hpp"
#include "cli/usage_error.hpp"
#include "gl/context.hpp"

#include <iomanip>
#include <iostream>
#include <memory>

namespace aolab {

namespace {

int check_command(const std::vector<std::string>& ids) {
  const PluginRegistry plugins = load_plugins_or_warn();
  std::vector<const PluginDescriptor*> checked;
  for (const std::string& id : ids) {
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

}  // namespace

Command declare_check(CLI::App& aolab) {
  return declare_command<std::vector<std::string>>(
      aolab, "check",
      "Runs the conformance suite on techniques found on the plugin search path. At 96x64 with the radius at 1 m: a "
      "flat plane stays unoccluded (min >= 0.98) from above and obliquely, a contact crease darkens (< 0.8) while open "
      "floor stays bright (> 0.95), darkening grows with the declared intensity parameter, values are finite and in "
      "[0, 1] with 1 on sky, every parameter reaches a shader or the plugin's code and every u_* uniform is set, and a "
      "base technique does the same under mssao. One line per check with its measured value; exit code 1 when one "
      "fails.",
      [](CLI::App& command, std::vector<std::string>& ids) {
        command.add_option("plugins", ids, "the plugins' ids")->type_name("PLUGIN")->required();
      },
      check_command);
}

}  // namespace aolab
