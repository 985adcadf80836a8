#include "scene/obj_face_check.hpp"

#include "scene/scene_error.hpp"

#include <array>
#include <charconv>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace aolab {
namespace {

// The three lists a face corner indexes: v, vt and vn, in the order of a corner's fields.
constexpr std::array<const char*, 3> kListNames{"vertex", "texture coordinate", "normal"};
constexpr std::array<std::string_view, 3> kListKeywords{"v", "vt", "vn"};

using Counts = std::array<long long, 3>;

// The line's first word; `fields` is left at the words after it.
std::string keyword_of(const std::string& line, std::istringstream& fields) {
  fields.str(line);
  fields.clear();
  std::string keyword;
  fields >> keyword;
  return keyword;
}

int list_of(std::string_view keyword) {
  for (std::size_t list = 0; list < kListKeywords.size(); ++list)
    if (keyword == kListKeywords[list]) return static_cast<int>(list);
  return -1;
}

std::vector<std::string> read_lines(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(std::move(line));
  return lines;
}

class FaceChecker {
 public:
  FaceChecker(const std::filesystem::path& file, const Counts& totals) : file_(file), totals_(totals) {}

  void check_corner(std::size_t line, std::string_view corner, const Counts& so_far) const {
    for (std::size_t list = 0; list < kListNames.size() && !corner.empty(); ++list) {
      const std::size_t slash = corner.find('/');
      const std::string_view field = corner.substr(0, slash);
      if (!field.empty()) check_index(line, field, list, so_far[list]);
      corner = slash == std::string_view::npos ? std::string_view() : corner.substr(slash + 1);
    }
  }

 private:
  void check_index(std::size_t line, std::string_view field, std::size_t list, long long so_far) const {
    long long index = 0;
    const auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), index);
    const std::string what = kListNames[list];
    if (error != std::errc() || end != field.data() + field.size())
      fail(line, "face " + what + " index '" + std::string(field) + "' is not an integer in range");
    if (index == 0) fail(line, "face refers to " + what + " 0; OBJ indices start at 1");
    if (index > totals_[list])
      fail(line, "face refers to " + what + " " + std::to_string(index) + ", but the file has " +
                     std::to_string(totals_[list]));
    if (index < 0 && -index > so_far)
      fail(line, "face refers to " + what + " " + std::to_string(index) + ", but only " + std::to_string(so_far) +
                     " precede the face");
  }

  [[noreturn]] void fail(std::size_t line, const std::string& message) const {
    throw SceneError(file_.string() + ":" + std::to_string(line + 1), message);
  }

  const std::filesystem::path& file_;
  const Counts& totals_;
};

}  // namespace

void check_obj_face_indices(const std::filesystem::path& file) {
  const std::vector<std::string> lines = read_lines(file);
  std::istringstream fields;
  Counts totals{};
  for (const std::string& line : lines)
    if (const int list = list_of(keyword_of(line, fields)); list >= 0) ++totals[static_cast<std::size_t>(list)];
  const FaceChecker checker(file, totals);
  Counts so_far{};
  for (std::size_t number = 0; number < lines.size(); ++number) {
    const std::string keyword = keyword_of(lines[number], fields);
    if (const int list = list_of(keyword); list >= 0) ++so_far[static_cast<std::size_t>(list)];
    if (keyword != "f") continue;
    for (std::string corner; fields >> corner;) checker.check_corner(number, corner, so_far);
  }
}

}  // namespace aolab
