#include "bench/sweep_identity.hpp"

#include "io/config_error.hpp"
#include "io/config_values.hpp"
#include "io/durable_file.hpp"
#include "io/json.hpp"
#include "pipeline/content_hash.hpp"

#include <cmath>
#include <fstream>
#include <iterator>

namespace aolab {
namespace {

std::string file_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

std::string sweep_hash(const Sweep& sweep, std::span<const Combination> combinations) {
  ContentHash hash;
  hash.add(sweep.name).add(std::to_string(sweep.frames)).add(std::to_string(sweep.warmup));
  hash.add(std::to_string(sweep.reference.rays)).add(falloff_name(sweep.reference.falloff));
  if (sweep.reference.screen_space_limit) hash.add("screen-space limit");  // earlier sweeps keep their hash
  if (!std::isinf(sweep.reference.limit_thickness))
    hash.add("limit thickness " + format_number(sweep.reference.limit_thickness));
  if (sweep.reference.limit_layers != 1) hash.add("limit layers " + std::to_string(sweep.reference.limit_layers));
  if (sweep.reference.radius) hash.add("reference radius " + format_number(*sweep.reference.radius));
  for (const std::string& measure : sweep.stability.measures) hash.add("stability " + measure);
  if (!sweep.stability.measures.empty()) hash.add(std::to_string(sweep.stability.frames));
  for (const SweepTechnique& technique : sweep.techniques) {
    hash.add(technique.name).add(file_text(technique.config));
    for (const SweepOverride& change : technique.set) hash.add(change.text());
  }
  for (const Combination& combination : combinations) hash.add(combination.key);
  return hash.hex();
}

SourceLocation identity_location(const std::filesystem::path& folder) {
  return {(folder / "sweep.json").string(), 0, 0, {}};
}

void write_identity(const std::filesystem::path& folder, const SweepIdentity& identity) {
  std::filesystem::create_directories(folder);
  replace_durably(folder / "sweep.json", json_text({{"name", identity.name},
                                                    {"hash", identity.hash},
                                                    {"source", identity.source},
                                                    {"combinations", identity.combinations},
                                                    {"shard", identity.shard}}));
}

SweepIdentity read_identity(const std::filesystem::path& folder) {
  const SourceLocation where = identity_location(folder);
  Json json;
  try {
    json = parse_json(file_text(folder / "sweep.json"));
  } catch (const std::runtime_error& error) {
    throw ConfigError(where, error.what());
  }
  const auto field = [&](const char* key, bool (Json::*is_type)() const noexcept, const char* expected) {
    const auto found = json.is_object() ? json.find(key) : json.end();
    if (found == json.end() || !((*found).*is_type)())
      throw ConfigError(where, std::string("expected ") + expected + " '" + key + "'");
    return *found;
  };
  const auto text = [&](const char* key) { return field(key, &Json::is_string, "a string").get<std::string>(); };
  const int combinations = field("combinations", &Json::is_number_unsigned, "a whole number").get<int>();
  return {text("name"), text("hash"), text("source"), combinations, text("shard")};
}

void claim_folder(const std::filesystem::path& folder, const SweepIdentity& identity) {
  if (!std::filesystem::exists(folder / "sweep.json")) {
    write_identity(folder, identity);
    return;
  }
  const SweepIdentity found = read_identity(folder);
  if (found.hash != identity.hash)
    throw ConfigError(identity_location(folder),
                      "this folder holds sweep '" + found.name + "' (" + found.source + ", hash " + found.hash +
                          "), not '" + identity.name + "' (" + identity.source + ", hash " + identity.hash +
                          "): give another --out, or remove the folder to start over");
  if (found.shard != identity.shard)
    throw ConfigError(identity_location(folder), "this folder holds shard " + found.shard + " of sweep '" + found.name +
                                                 "', not shard " + identity.shard + ": give another --out");
}

}  // namespace aolab
