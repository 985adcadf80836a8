// JSON as aolab writes and reads it: nlohmann's ordered_json, so fields keep the order they were
// set in. Written numbers carry the 9 significant digits of the float data they come from, and a
// number that is not finite is written as null.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace aolab {

using Json = nlohmann::ordered_json;

// `count` floats as a JSON array.
Json json_numbers(const float* values, int count);

// Indented by two spaces, with a final newline.
std::string json_text(const Json& json);
// One line, without the newline: a row of a .jsonl file.
std::string json_line(const Json& json);

void write_json_file(const std::filesystem::path& file, const Json& json);

// Throws std::runtime_error "<file>: not JSON: <reason>" (or "cannot read").
Json read_json_file(const std::filesystem::path& file);
// Throws std::runtime_error "not JSON: <reason>".
Json parse_json(const std::string& text);

}  // namespace aolab
