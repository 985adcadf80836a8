#include "cli/command_line.hpp"

#include "cli/usage_error.hpp"
#include "io/text_escape.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace aolab {

namespace {

std::string number_text(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

// "'bench merge'": the command as messages name it, without "aolab ".
std::string quoted_name(const CLI::App& command) {
  return "'" + command_path(command).substr(std::string("aolab ").size()) + "'";
}

// The option CLI11 names at the start of its message ("--out: 1 required TEXT missing").
const CLI::Option* option_named_in(const CLI::App& command, const std::string& message, const std::string& end) {
  const std::size_t at = message.find(end);
  if (at == std::string::npos) return nullptr;
  return command.get_option_no_throw(message.substr(0, at));
}

// The command the parse reached: the deepest subcommand that was given.
const CLI::App& reached(const CLI::App& aolab) {
  const CLI::App* command = &aolab;
  while (!command->get_subcommands().empty()) command = command->get_subcommands().front();
  return *command;
}

// "--frames expects a value" (at the end of the command line; one before another option is refused
// by refuse_options_as_values).
std::string missing_value_message(const CLI::Option& option) {
  const int count = option.get_items_expected_min();
  return option.get_name() + " expects " +
         (count > 1 ? std::to_string(count) + " values (" + option.get_type_name() + ")" : std::string("a value"));
}

std::string missing_message(const CLI::App& command, const CLI::Option& option) {
  const std::string what = option.get_positional() ? option.get_type_name()
                                                   : option.get_name() + " " + option.get_type_name();
  return quoted_name(command) + " needs " + what + ": " + option.get_description();
}

}  // namespace

int parse_count(const std::string& option, const std::string& text, int minimum, int maximum) {
  int value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error == std::errc() && end == text.data() + text.size() && value >= minimum && value <= maximum) return value;
  if (maximum == std::numeric_limits<int>::max())
    throw UsageError(option + " expects an integer >= " + std::to_string(minimum) + ", got '" + text + "'");
  throw UsageError(option + " expects an integer from " + std::to_string(minimum) + " to " + std::to_string(maximum) +
                   ", got '" + text + "'");
}

float parse_positive(const std::string& option, const std::string& text) {
  float value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || !(value > 0) || !std::isfinite(value))
    throw UsageError(option + " expects a finite number > 0, got '" + text + "'");
  return value;
}

double parse_budget(const std::string& option, const std::string& text) {
  parse_positive(option, text);
  return std::stod(text);
}

CLI::Option* add_count(CLI::App& command, const std::string& name, int& target, int minimum, int maximum,
                       const std::string& help) {
  const std::string range = maximum == std::numeric_limits<int>::max()
                                ? ", at least " + std::to_string(minimum)
                                : ", from " + std::to_string(minimum) + " to " + std::to_string(maximum);
  return add_parsed<int>(
             command, name, "N", target,
             [name, minimum, maximum](const std::string& text) { return parse_count(name, text, minimum, maximum); },
             help + range)
      ->default_str(std::to_string(target));
}

CLI::Option* add_positive(CLI::App& command, const std::string& name, const std::string& placeholder, float& target,
                          const std::string& help) {
  return add_parsed<float>(command, name, placeholder, target,
                           [name](const std::string& text) { return parse_positive(name, text); }, help)
      ->default_str(number_text(target));
}

CLI::Option* add_positive(CLI::App& command, const std::string& name, const std::string& placeholder,
                          std::optional<float>& target, const std::string& help) {
  return add_parsed<std::optional<float>>(command, name, placeholder, target,
                                          [name](const std::string& text) { return parse_positive(name, text); }, help);
}

CLI::Option* add_budget(CLI::App& command, const std::string& name, std::optional<double>& target,
                        const std::string& help) {
  return add_parsed<std::optional<double>>(command, name, "B", target,
                                           [name](const std::string& text) { return parse_budget(name, text); }, help);
}

CLI::Option* add_path(CLI::App& command, const std::string& name, const std::string& placeholder,
                      std::filesystem::path& target, const std::string& help) {
  return add_parsed<std::filesystem::path>(
             command, name, placeholder, target, [](const std::string& text) { return std::filesystem::path(text); },
             help)
      ->default_str(target.string());
}

CLI::Option* add_path(CLI::App& command, const std::string& name, const std::string& placeholder,
                      std::optional<std::filesystem::path>& target, const std::string& help) {
  return add_parsed<std::optional<std::filesystem::path>>(
      command, name, placeholder, target, [](const std::string& text) { return std::filesystem::path(text); }, help);
}

CLI::Option* add_paths(CLI::App& command, const std::string& name, const std::string& placeholder,
                       std::vector<std::filesystem::path>& target, const std::string& help) {
  return command
      .add_option_function<std::vector<std::string>>(
          name, [&target](const std::vector<std::string>& texts) { target.assign(texts.begin(), texts.end()); }, help)
      ->type_name(placeholder);
}

bool any_given(const CLI::App& command, const std::string& group) {
  for (const CLI::Option* option : command.get_options())
    if (option->get_group() == group && option->count() > 0) return true;
  return false;
}

std::string command_path(const CLI::App& command) {
  return command.get_parent() ? command_path(*command.get_parent()) + " " + command.get_name() : command.get_name();
}

void require_only_declared(const CLI::App& command) {
  const std::vector<std::string> extra = command.remaining();
  if (extra.empty()) return;
  const std::string name = quoted_name(command);
  if (extra[0].starts_with("-")) throw UsageError("unknown option '" + extra[0] + "' for " + name);
  std::string positionals;
  for (const CLI::Option* option : command.get_options([](const CLI::Option* o) { return o->get_positional(); }))
    positionals += (positionals.empty() ? "" : " ") + option->get_type_name();
  if (positionals.empty()) throw UsageError(name + " takes no arguments, got '" + extra[0] + "'");
  throw UsageError(name + " takes " + positionals + ", got one more: '" + extra[0] + "'");
}

void throw_missing(const CLI::App& command, const CLI::Option& option) {
  throw UsageError(missing_message(command, option));
}

void require_at_most_one(const CLI::App& command, const std::vector<std::string>& options) {
  std::string list;
  for (std::size_t i = 0; i < options.size(); ++i)
    list += (i == 0 ? "" : i + 1 == options.size() ? " and " : ", ") + options[i];
  bool one_given = false;
  for (const std::string& option : options) {
    if (command.count(option) == 0) continue;
    if (one_given) throw UsageError(quoted_name(command) + " takes one of " + list + ", got " + option + " as well");
    one_given = true;
  }
}

void refuse_options_as_values(CLI::App& command) {
  for (CLI::Option* option : command.get_options()) {
    if (option->get_positional() || option->get_items_expected_max() == 0) continue;
    option->each([name = option->get_name()](const std::string& value) {
      if (value.starts_with("--")) throw UsageError(name + " expects a value, got the option '" + value + "'");
    });
  }
  for (CLI::App* subcommand : command.get_subcommands([](CLI::App*) { return true; })) refuse_options_as_values(*subcommand);
}

std::string usage_message(const CLI::App& aolab, const CLI::ParseError& error) {
  const CLI::App& command = reached(aolab);
  const std::string message = error.what();
  if (dynamic_cast<const CLI::ArgumentMismatch*>(&error))
    if (const CLI::Option* option = option_named_in(command, message, ":"))
      return missing_value_message(*option);
  if (dynamic_cast<const CLI::RequiredError*>(&error))
    if (const CLI::Option* option = option_named_in(command, message, " is required"))
      return missing_message(command, *option);
  return one_line(message);
}

}  // namespace aolab
