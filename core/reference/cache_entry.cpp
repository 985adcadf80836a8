#include "reference/cache_entry.hpp"

#include "metrics/error_metrics.hpp"
#include "pipeline/content_hash.hpp"

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <span>

namespace aolab {

namespace {

constexpr std::string_view kMagic = "aolab-cache-entry 1\n";
constexpr std::string_view kDataTag = "data ";
constexpr std::size_t kMaxHeaderBytes = 4096;
constexpr std::string_view kByteOrder = std::endian::native == std::endian::little ? "f32le" : "f32be";

std::string number_text(float value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", static_cast<double>(value));  // round-trips a float
  return text;
}

std::string data_line(std::string_view data) {
  ContentHash hash;
  hash.add_bytes(std::span(data));
  return std::string(kDataTag) + std::to_string(data.size()) + " " + std::string(kByteOrder) + " fnv1a64 " +
         hash.hex() + "\n";
}

// The value after `name ` on the label's line of that name, or empty.
std::string_view field(std::string_view lines, std::string_view name) {
  for (std::size_t at = 0; at < lines.size();) {
    const std::size_t end = lines.find('\n', at);
    const std::string_view line = lines.substr(at, end - at);
    if (line.size() > name.size() && line.starts_with(name) && line[name.size()] == ' ')
      return line.substr(name.size() + 1);
    if (end == std::string_view::npos) break;
    at = end + 1;
  }
  return {};
}

bool parse_size(std::string_view text, int& width, int& height) {
  const std::size_t x = text.find('x');
  if (x == std::string_view::npos) return false;
  const auto parse = [](std::string_view digits, int& value) {
    const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    return error == std::errc() && end == digits.data() + digits.size() && value > 0 && value <= 1 << 16;
  };
  return parse(text.substr(0, x), width) && parse(text.substr(x + 1), height);
}

bool is_visibility(float value) { return value == kNoGeometry || (value >= 0.0f && value <= 1.0f); }

struct Header {
  std::string_view label;      // the lines between the magic and the data line
  std::string_view data_line;  // with its newline
  std::size_t data_start = 0;
};

std::variant<Header, EntryProblem> split_header(std::string_view bytes) {
  const EntryProblem foreign{"not a cache entry of this aolab (an older one's, or not an entry at all)"};
  if (!bytes.starts_with(kMagic)) return foreign;
  const std::size_t data_at = bytes.find("\n" + std::string(kDataTag), kMagic.size() - 1);
  if (data_at == std::string_view::npos || data_at > kMaxHeaderBytes) return foreign;
  const std::size_t data_end = bytes.find('\n', data_at + 1);
  if (data_end == std::string_view::npos) return foreign;
  return Header{bytes.substr(kMagic.size(), data_at + 1 - kMagic.size()), bytes.substr(data_at + 1, data_end - data_at),
                data_end + 1};
}

}  // namespace

EntryLabel entry_label(std::string_view key, const ReferenceSettings& settings, int width, int height) {
  const bool limit = settings.occluders == Occluders::ScreenSpace;
  std::string lines = "key " + std::string(key) + "\nproduct " + (limit ? "screen-space-limit" : "reference") +
                      "\nsize " + std::to_string(width) + "x" + std::to_string(height) + "\nrays " +
                      std::to_string(settings.rays) + "\nradius " + number_text(settings.radius) + "\nfalloff " +
                      std::string(falloff_name(settings.falloff)) + "\n";
  if (limit) {
    lines += "thickness " + number_text(settings.thickness) + "\nmarch_step_px " + number_text(settings.march_step_px) +
             "\nlayers " + std::to_string(settings.layers) + "\n";
    if (settings.layers == 2) lines += "min_separation " + number_text(settings.min_separation) + "\n";
  }
  return {lines};
}

std::string encode_entry(const EntryLabel& label, const Image& visibility) {
  const std::string_view data(reinterpret_cast<const char*>(visibility.pixels.data()),
                              visibility.pixels.size() * sizeof(float));
  return std::string(kMagic) + label.lines + data_line(data) + std::string(data);
}

std::variant<Image, EntryProblem> decode_entry(std::string_view bytes, std::string_view key, const EntryLabel* expected) {
  const auto split = split_header(bytes);
  if (const auto* problem = std::get_if<EntryProblem>(&split)) return *problem;
  const Header& header = std::get<Header>(split);
  if (field(header.label, "key") != key)
    return EntryProblem{"its header's key '" + std::string(field(header.label, "key")) + "' is not its file name's"};
  if (expected && header.label != expected->lines)
    return EntryProblem{"computed for another request (" + std::string(field(header.label, "product")) + ", size " +
                        std::string(field(header.label, "size")) + ", rays " + std::string(field(header.label, "rays")) +
                        ")"};
  Image image{0, 0, 1, {}};
  if (!parse_size(field(header.label, "size"), image.width, image.height))
    return EntryProblem{"its header has no valid size"};
  const std::size_t expected_bytes = static_cast<std::size_t>(image.width) * image.height * sizeof(float);
  const std::string_view data = bytes.substr(header.data_start);
  if (data.size() != expected_bytes)
    return EntryProblem{(data.size() < expected_bytes ? "truncated: " : "too long: ") + std::to_string(data.size()) +
                        " data bytes where its " + std::string(field(header.label, "size")) + " pixels have " +
                        std::to_string(expected_bytes)};
  if (header.data_line != data_line(data)) return EntryProblem{"checksum mismatch: the data changed after it was written"};
  image.pixels.resize(static_cast<std::size_t>(image.width) * image.height);
  std::memcpy(image.pixels.data(), data.data(), data.size());
  for (std::size_t i = 0; i < image.pixels.size(); ++i)
    if (!is_visibility(image.pixels[i]))
      return EntryProblem{"pixel " + std::to_string(i) + " is " + number_text(image.pixels[i]) +
                          ", not a visibility in [0, 1] or the sky marker -1"};
  return image;
}

}  // namespace aolab
