#include "cli/command_line.hpp"
#include "cli/commands.hpp"
#include "cli/help_text.hpp"
#include "cli/usage_error.hpp"
#include "gl/context.hpp"
#include "io/text_escape.hpp"
#include "io/config_error.hpp"
#include "scene/scene_error.hpp"

#include <iostream>
#include <string>
#include <vector>

namespace aolab {
namespace {

struct Aolab {
  CLI::App app{"A lab for screen-space ambient occlusion", "aolab"};
  std::vector<Command> commands;
  bool help_markdown = false;
  bool help_summary_markdown = false;
};

// Every command, in the order `aolab --help` lists them.
void declare(Aolab& aolab) {
  CLI::App& app = aolab.app;
  app.formatter(std::make_shared<HelpFormatter>());
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  app.allow_extras();
  app.require_subcommand(0, 1);
  // The docs' command reference (scripts/update-docs.py); group "" keeps them out of the help.
  app.add_flag("--help-markdown", aolab.help_markdown, "every command's options in Markdown")->group("");
  app.add_flag("--help-summary-markdown", aolab.help_summary_markdown, "the commands in Markdown")->group("");
  for (Command command : {declare_run(app), declare_view(app), declare_reference(app), declare_compare(app)})
    aolab.commands.push_back(command);
  for (const Command& command : declare_bench(app)) aolab.commands.push_back(command);
  for (Command command : {declare_report(app), declare_stability(app), declare_tune(app), declare_recommend(app),
                          declare_cache(app), declare_plugins(app), declare_scenes(app), declare_new_plugin(app),
                          declare_check(app)})
    aolab.commands.push_back(command);
  CLI::App* help = app.add_subcommand("help", "Prints the list of commands, as aolab --help does.");
  aolab.commands.push_back({help, [&app] {
                              std::cout << aolab_help(app);
                              return 0;
                            }});
  for (const Command& command : aolab.commands) command.app->allow_extras();
  refuse_options_as_values(app);
}

std::string command_names(const CLI::App& app) {
  std::string names;
  for (const CLI::App* command : app.get_subcommands([](const CLI::App*) { return true; }))
    names += (names.empty() ? "" : ", ") + command->get_name();
  return names;
}

// Runs the command the command line names, once it is known to hold only what that command declares.
int run(const Aolab& aolab) {
  if (aolab.help_markdown) std::cout << options_markdown(aolab.app);
  if (aolab.help_summary_markdown) std::cout << commands_markdown(aolab.app);
  if (aolab.help_markdown || aolab.help_summary_markdown) return 0;
  for (const Command& command : aolab.commands)
    if (command.app->parsed() && command.app->get_subcommands().empty()) {
      require_only_declared(*command.app);
      return command.run();
    }
  const std::vector<std::string> extra = aolab.app.remaining();
  throw UsageError("unknown command '" + (extra.empty() ? std::string() : extra[0]) +
                   "' (commands: " + command_names(aolab.app) + ")");
}

}  // namespace
}  // namespace aolab

int main(int argc, char** argv) {
  aolab::Aolab aolab;
  aolab::declare(aolab);
  if (argc < 2) {
    std::cout << aolab::aolab_help(aolab.app);
    return 2;
  }
  try {
    try {
      aolab.app.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
      std::cout << aolab.app.help();
      return 0;
    } catch (const CLI::ParseError& error) {
      throw aolab::UsageError(aolab::usage_message(aolab.app, error));
    }
    return aolab::run(aolab);
  } catch (const aolab::ConfigError& error) {
    std::cerr << aolab::one_line(error.what()) << "\n";
    return 2;
  } catch (const aolab::SceneError& error) {
    std::cerr << aolab::one_line(error.what()) << "\n";
    return 2;
  } catch (const aolab::UsageError& error) {
    std::cerr << "aolab: " << aolab::one_line(error.what()) << "\n";
    return 2;
  } catch (const aolab::ContextError& error) {
    std::cerr << "aolab: " << aolab::one_line(error.what()) << "\n";
    return 2;
  } catch (const std::exception& error) {
    std::cerr << "aolab: error: " << error.what() << "\n";  // shader logs keep their lines
    return 1;
  }
}
