// The help printed by `aolab --help` and `aolab CMD --help`, and the docs' command reference, all
// made from the commands' declarations.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace aolab {

// Prints a command's help (or aolab's, for the top level) as CLI11's `--help` asks.
class HelpFormatter : public CLI::FormatterBase {
 public:
  std::string make_help(const CLI::App* app, std::string name, CLI::AppFormatMode mode) const override;
};

// "usage: aolab run CONFIG [--out DIR] ...", its description and its options, then the usage of
// its own subcommands (bench merge).
std::string command_help(const CLI::App& command);
// Every command with the first sentence of its description.
std::string aolab_help(const CLI::App& aolab);
// The table of commands in Markdown, for the README.
std::string commands_markdown(const CLI::App& aolab);
// Every command's usage, description and table of options in Markdown, for docs/commands.md.
std::string options_markdown(const CLI::App& aolab);

}  // namespace aolab
