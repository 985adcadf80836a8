#include "shader/shader_source.hpp"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <functional>
#include <regex>
#include <sstream>

namespace aolab {
namespace {

std::optional<std::string> read_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return std::nullopt;
  return text.str();
}

std::size_t hash_text(std::string_view text) { return std::hash<std::string_view>{}(text); }

// A final newline ends the last line rather than starting an empty one.
std::vector<std::string_view> split_lines(std::string_view text) {
  std::vector<std::string_view> lines;
  while (!text.empty()) {
    const std::size_t newline = text.find('\n');
    lines.push_back(text.substr(0, newline));
    text = newline == std::string_view::npos ? std::string_view() : text.substr(newline + 1);
  }
  return lines;
}

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

std::string_view trim(std::string_view text) {
  while (!text.empty() && is_blank(text.front())) text.remove_prefix(1);
  while (!text.empty() && is_blank(text.back())) text.remove_suffix(1);
  return text;
}

// What follows `#name` when the line is that preprocessor directive.
std::optional<std::string_view> directive_argument(std::string_view line, std::string_view name) {
  line = trim(line);
  if (!line.starts_with('#')) return std::nullopt;
  line = trim(line.substr(1));
  if (!line.starts_with(name)) return std::nullopt;
  const std::string_view rest = line.substr(name.size());
  if (!rest.empty() && !is_blank(rest.front())) return std::nullopt;
  return trim(rest);
}

bool is_version_line(std::string_view line) { return directive_argument(line, "version").has_value(); }

// "name" -> name; anything else -> nullopt.
std::optional<std::string_view> quoted(std::string_view argument) {
  if (argument.size() < 3 || argument.front() != '"' || argument.back() != '"') return std::nullopt;
  const std::string_view name = argument.substr(1, argument.size() - 2);
  if (name.find('"') != std::string_view::npos) return std::nullopt;
  return name;
}

class Expander {
 public:
  explicit Expander(const ShaderSearchPath& paths) : paths_(paths) {}

  ShaderSource run(const std::filesystem::path& top, std::span<const std::string> defines) {
    const std::string text = read(top, top.string() + ": cannot read the file");
    add_file(top, text);
    std::vector<std::string_view> lines = split_lines(text);
    const auto version = std::find_if(lines.begin(), lines.end(), is_version_line);
    if (version != lines.end()) {
      emit(*version);
      *version = {};  // keeps the line count, so #line 1 below stays right
    }
    for (const std::string& define : defines) emit("#define " + define);
    emit_line_directive(1, 0);
    append(0, lines);
    return std::move(source_);
  }

 private:
  void append(std::size_t file, const std::vector<std::string_view>& lines) {
    chain_.push_back(file);
    for (std::size_t i = 0; i < lines.size(); ++i) {
      if (std::optional<std::string_view> argument = directive_argument(lines[i], "include"))
        include(file, static_cast<int>(i + 1), *argument);
      else
        emit(lines[i]);
    }
    chain_.pop_back();
  }

  void include(std::size_t parent, int line, std::string_view argument) {
    const std::string where = source_.files[parent].path.string() + ":" + std::to_string(line) + ": ";
    const std::optional<std::string_view> name = quoted(argument);
    if (!name) fail(where + "malformed #include, expected #include \"path\"");
    const std::optional<std::filesystem::path> file = find_include(parent, *name);
    if (!file) fail(where + "cannot find include '" + std::string(*name) + "'");
    const std::optional<std::size_t> known = index_of(*file);
    if (known && std::find(chain_.begin(), chain_.end(), *known) != chain_.end())
      fail(where + "include cycle: " + chain_text() + " -> " + file->string());
    if (known) {
      emit({});  // already included once: nothing to add, but the line count must hold
      return;
    }
    const std::string text = read(*file, where + "cannot read include '" + file->string() + "'");
    const std::size_t child = add_file(*file, text);
    emit_line_directive(1, child);
    append(child, split_lines(text));
    emit_line_directive(line + 1, parent);
  }

  std::optional<std::filesystem::path> find_include(std::size_t parent, std::string_view name) const {
    const std::filesystem::path beside = source_.files[parent].path.parent_path() / name;
    if (std::filesystem::is_regular_file(beside)) return std::filesystem::absolute(beside).lexically_normal();
    return paths_.find(name);
  }

  std::optional<std::size_t> index_of(const std::filesystem::path& file) const {
    for (std::size_t i = 0; i < source_.files.size(); ++i)
      if (source_.files[i].path == file) return i;
    return std::nullopt;
  }

  std::string chain_text() const {
    std::string text;
    for (std::size_t file : chain_) text += (text.empty() ? "" : " -> ") + source_.files[file].path.string();
    return text;
  }

  std::string read(const std::filesystem::path& file, const std::string& error) {
    std::optional<std::string> text = read_text(file);
    if (!text) fail(error);
    return std::move(*text);
  }

  std::size_t add_file(const std::filesystem::path& file, std::string_view text) {
    source_.files.push_back({file, hash_text(text)});
    return source_.files.size() - 1;
  }

  void emit(std::string_view line) {
    source_.text += line;
    source_.text += '\n';
  }

  void emit_line_directive(int line, std::size_t file) {
    emit("#line " + std::to_string(line) + " " + std::to_string(file));
  }

  [[noreturn]] void fail(const std::string& message) const { throw ShaderError(message, source_.files); }

  const ShaderSearchPath& paths_;
  ShaderSource source_;
  std::vector<std::size_t> chain_;  // the files being expanded, outermost first
};

std::string map_log_line(std::string_view line, const std::vector<ShaderFile>& files) {
  static const std::regex mesa(R"(^(\d+):(\d+)\(\d+\): (.*)$)");
  static const std::regex nvidia(R"(^(\d+)\((\d+)\) : (.*)$)");
  std::cmatch match;
  const char* begin = line.data();
  const char* end = begin + line.size();
  if (!std::regex_match(begin, end, match, mesa) && !std::regex_match(begin, end, match, nvidia))
    return std::string(line);
  std::size_t file = 0;
  if (std::from_chars(match[1].first, match[1].second, file).ec != std::errc() || file >= files.size())
    return std::string(line);
  return files[file].path.string() + ":" + match[2].str() + ": " + match[3].str();
}

}  // namespace

std::string ShaderSource::map_log(std::string_view driver_log) const {
  std::string mapped;
  for (std::string_view line : split_lines(driver_log)) {
    if (!mapped.empty()) mapped += '\n';
    mapped += map_log_line(line, files);
  }
  return mapped;
}

ShaderSource expand_shader(const std::filesystem::path& file, const ShaderSearchPath& paths,
                           std::span<const std::string> defines) {
  return Expander(paths).run(std::filesystem::absolute(file).lexically_normal(), defines);
}

std::optional<std::size_t> file_content_hash(const std::filesystem::path& file) {
  const std::optional<std::string> text = read_text(file);
  if (!text) return std::nullopt;
  return hash_text(*text);
}

}  // namespace aolab
