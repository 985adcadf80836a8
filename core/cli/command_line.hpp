// How a command declares its options (CLI11) in the project's terms: each kind of value checks its
// text and says what was wrong in one line that names the option and what the user typed, and each
// declaration carries its default and help, which `--help` and the docs print.
#pragma once

#include <CLI/CLI.hpp>

#include <filesystem>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

namespace aolab {

// A command as declared: its CLI11 subcommand, whose options write the values they are bound to,
// and what it does with them once the command line is parsed (returns the exit code).
struct Command {
  CLI::App* app;
  std::function<int()> run;
};

// The command `name` under `parent`: `declare` binds its options to an Args the command owns, and
// `run` runs it with them (and with the parsed command, when it takes one).
template <class Args, class Declare, class Run>
Command declare_command(CLI::App& parent, const std::string& name, const std::string& description, Declare declare,
                        Run run) {
  CLI::App* command = parent.add_subcommand(name, description);
  auto args = std::make_shared<Args>();
  declare(*command, *args);
  return {command, [args, command, run] {
            if constexpr (std::is_invocable_v<Run, Args&, const CLI::App&>) return run(*args, *command);
            else return run(*args);
          }};
}

// An integer from `minimum` to `maximum`, or a UsageError naming the option and the range.
int parse_count(const std::string& option, const std::string& text, int minimum,
                int maximum = std::numeric_limits<int>::max());
float parse_positive(const std::string& option, const std::string& text);
// A time budget in ms, checked as parse_positive does, at double precision (0.001 stays 0.001).
double parse_budget(const std::string& option, const std::string& text);

// An option whose value `parse` makes from the text as typed (throwing UsageError when it cannot);
// `placeholder` stands for the value in the usage line.
template <class T>
CLI::Option* add_parsed(CLI::App& command, const std::string& name, const std::string& placeholder, T& target,
                        std::function<T(const std::string&)> parse, const std::string& help) {
  return command
      .add_option_function<std::string>(
          name, [&target, parse = std::move(parse)](const std::string& text) { target = parse(text); }, help)
      ->type_name(placeholder);
}

// The kinds of value most options take; the target's value when declared is the default shown.
CLI::Option* add_count(CLI::App& command, const std::string& name, int& target, int minimum, int maximum,
                       const std::string& help);
CLI::Option* add_positive(CLI::App& command, const std::string& name, const std::string& placeholder, float& target,
                          const std::string& help);
CLI::Option* add_positive(CLI::App& command, const std::string& name, const std::string& placeholder,
                          std::optional<float>& target, const std::string& help);
CLI::Option* add_budget(CLI::App& command, const std::string& name, std::optional<double>& target,
                        const std::string& help);
CLI::Option* add_path(CLI::App& command, const std::string& name, const std::string& placeholder,
                      std::filesystem::path& target, const std::string& help);
CLI::Option* add_path(CLI::App& command, const std::string& name, const std::string& placeholder,
                      std::optional<std::filesystem::path>& target, const std::string& help);
// One path or more, as a command's last positional argument (CONFIG..., DIR...).
CLI::Option* add_paths(CLI::App& command, const std::string& name, const std::string& placeholder,
                       std::vector<std::filesystem::path>& target, const std::string& help);
// A comma-separated list ("0.1,0.3,1"), each item made by `parse`; a repeated option adds to it.
template <class T>
CLI::Option* add_list(CLI::App& command, const std::string& name, const std::string& placeholder,
                      std::vector<T>& target, std::function<T(const std::string&)> parse, const std::string& help) {
  return command
      .add_option_function<std::vector<std::string>>(
          name,
          [&target, parse = std::move(parse)](const std::vector<std::string>& items) {
            target.clear();
            for (const std::string& item : items) target.push_back(parse(item));
          },
          help)
      ->delimiter(',')
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->type_name(placeholder);
}

// The options of `command` in `group`, any of them given.
bool any_given(const CLI::App& command, const std::string& group);

// A UsageError for the first argument `command` did not declare (an unknown option, or one
// positional argument more than it takes), if any.
void require_only_declared(const CLI::App& command);
// "'tune' needs --reference-radius R: <its help>".
[[noreturn]] void throw_missing(const CLI::App& command, const CLI::Option& option);
// "'cache' takes one of --verify, --prune and --clear, got --clear as well" when more than one of
// `options` (in declaration order) was given.
void require_at_most_one(const CLI::App& command, const std::vector<std::string>& options);

// CLI11 takes "--dump" in "--out --dump" as --out's value; this makes every option of `command` and
// its subcommands refuse a value that starts with "--" instead, naming both.
void refuse_options_as_values(CLI::App& command);
// The project's one-line message for a command line CLI11 refused.
std::string usage_message(const CLI::App& aolab, const CLI::ParseError& error);

// "aolab run", "aolab bench merge": the command's name as typed.
std::string command_path(const CLI::App& command);

}  // namespace aolab
