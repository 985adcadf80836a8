#include "cli/help_text.hpp"

#include "cli/command_line.hpp"

#include <sstream>
#include <vector>

namespace aolab {

namespace {

constexpr std::size_t kWidth = 100;
constexpr std::size_t kOptionColumn = 28;

// Not the hidden options, and not --help, which `aolab --help` explains once.
bool shown(const CLI::Option* option) { return !option->get_group().empty() && option->get_name() != "--help"; }
bool repeats(const CLI::Option& option) {
  return option.get_positional() ? option.get_expected_max() > 1
                                 : option.get_multi_option_policy() == CLI::MultiOptionPolicy::TakeAll;
}

// "--out DIR", "--dump", "CONFIG...".
std::string option_text(const CLI::Option& option) {
  if (option.get_positional()) return option.get_type_name() + (repeats(option) ? "..." : "");
  const std::string value = option.get_items_expected_max() > 0 ? " " + option.get_type_name() : "";
  return option.get_name() + value;
}

std::vector<const CLI::Option*> options_of(const CLI::App& command) {
  return command.get_options([](const CLI::Option* option) { return shown(option); });
}

// `pieces` joined by spaces from `column` on, each line at most kWidth wide where it can be, every
// line after the first indented by `indent`; `after_text`: the first piece follows text on its line.
std::string wrapped(const std::vector<std::string>& pieces, std::size_t column, std::size_t indent, bool after_text) {
  std::string out;
  bool line_has_text = after_text;
  for (const std::string& piece : pieces) {
    if (line_has_text && column + 1 + piece.size() > kWidth) {
      out += "\n" + std::string(indent, ' ');
      column = indent;
      line_has_text = false;
    }
    if (line_has_text) {
      out += ' ';
      ++column;
    }
    out += piece;
    column += piece.size();
    line_has_text = true;
  }
  return out;
}

std::string wrapped(const std::string& text, std::size_t column, std::size_t indent) {
  std::istringstream in(text);
  std::vector<std::string> words;
  for (std::string word; in >> word;) words.push_back(word);
  return wrapped(words, column, indent, false);
}

std::vector<std::string> usage_items(const CLI::App& command) {
  std::vector<std::string> items;
  for (const CLI::Option* option : options_of(command)) {
    const std::string text = option_text(*option);
    const bool bare = option->get_positional() || option->get_required();
    items.push_back(bare ? text : "[" + text + "]" + (repeats(*option) ? "..." : ""));
  }
  return items;
}

std::string usage_line(const CLI::App& command) {
  const std::vector<std::string> items = usage_items(command);
  const std::string start = "usage: " + command_path(command);
  return start + wrapped(items, start.size(), start.size() + 1, true) + "\n";
}

std::string help_with_default(const CLI::Option& option) {
  const std::string fallback = option.get_default_str();
  return option.get_description() + (fallback.empty() ? "" : " (default " + fallback + ")");
}

std::string options_help(const CLI::App& command) {
  std::string help, group;
  for (const CLI::Option* option : options_of(command)) {
    if (option->get_group() != group) {
      group = option->get_group();
      help += "\n" + (group == "Options" ? std::string("options") : group + " options") + ":\n";
    }
    std::string line = "  " + option_text(*option);
    line += line.size() + 2 > kOptionColumn ? "\n" + std::string(kOptionColumn, ' ')
                                            : std::string(kOptionColumn - line.size(), ' ');
    help += line + wrapped(help_with_default(*option), kOptionColumn, kOptionColumn) + "\n";
  }
  return help;
}

std::string first_sentence(const std::string& text) {
  const std::size_t end = text.find(". ");
  return end == std::string::npos ? text : text.substr(0, end + 1);
}

std::vector<const CLI::App*> commands_of(const CLI::App& aolab) {
  return aolab.get_subcommands([](const CLI::App*) { return true; });
}

// Text for Markdown: '<' would open an HTML tag, and a '|' end a table cell.
std::string markdown(const std::string& text) {
  std::string escaped;
  for (char c : text) escaped += c == '|' ? std::string("\\|") : c == '<' ? std::string("&lt;") : std::string(1, c);
  return escaped;
}

std::string code(const std::string& text) { return text.empty() ? "" : "`" + text + "`"; }

std::string command_markdown(const CLI::App& command) {
  std::string usage = "    " + command_path(command);
  for (const std::string& item : usage_items(command)) usage += " " + item;
  std::string text = "### " + command_path(command) + "\n\n" + usage + "\n\n" + markdown(command.get_description()) + "\n";
  const std::vector<const CLI::Option*> options = options_of(command);
  if (!options.empty()) text += "\n| option | what it does | default |\n|---|---|---|\n";
  for (const CLI::Option* option : options)
    text += "| " + code(option_text(*option)) + " | " + markdown(option->get_description()) + " | " +
            code(option->get_default_str()) + " |\n";
  for (const CLI::App* subcommand : commands_of(command)) text += "\n" + command_markdown(*subcommand);
  return text;
}

}  // namespace

std::string HelpFormatter::make_help(const CLI::App* app, std::string, CLI::AppFormatMode) const {
  return app->get_parent() ? command_help(*app) : aolab_help(*app);
}

std::string command_help(const CLI::App& command) {
  std::string help = usage_line(command) + "\n  " + wrapped(command.get_description(), 2, 2) + "\n" + options_help(command);
  for (const CLI::App* subcommand : commands_of(command)) help += "\n" + command_help(*subcommand);
  return help;
}

std::string aolab_help(const CLI::App& aolab) {
  std::string help = "usage: aolab <command> [options]; aolab <command> --help lists the command's options\n\n"
                     "commands:\n";
  for (const CLI::App* command : commands_of(aolab)) {
    std::string line = "  " + command->get_name();
    line += std::string(line.size() < 14 ? 14 - line.size() : 1, ' ');
    help += line + wrapped(first_sentence(command->get_description()), 14, 14) + "\n";
  }
  return help;
}

std::string commands_markdown(const CLI::App& aolab) {
  std::string text = "| command | what it does |\n|---|---|\n";
  for (const CLI::App* command : commands_of(aolab))
    text += "| `aolab " + command->get_name() + "` | " + markdown(first_sentence(command->get_description())) + " |\n";
  return text;
}

std::string options_markdown(const CLI::App& aolab) {
  std::string text;
  for (const CLI::App* command : commands_of(aolab)) text += (text.empty() ? "" : "\n") + command_markdown(*command);
  return text;
}

}  // namespace aolab
