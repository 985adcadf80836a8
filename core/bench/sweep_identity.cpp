#include "bench/sweep_identity.hpp"

#include "bench/durable_file.hpp"
#include "pipeline/config_error.hpp"
#include "pipeline/config_node.hpp"
#include "pipeline/config_values.hpp"
#include "pipeline/content_hash.hpp"
#include "pipeline/json_writer.hpp"
#include "pipeline/yaml_file.hpp"

#include <fstream>
#include <iterator>
#include <sstream>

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
  std::ostringstream out;
  JsonWriter(out)
      .begin_object()
      .field("name", identity.name)
      .field("hash", identity.hash)
      .field("source", identity.source)
      .field("combinations", identity.combinations)
      .field("shard", identity.shard)
      .end_object();
  std::filesystem::create_directories(folder);
  replace_durably(folder / "sweep.json", out.str());
}

SweepIdentity read_identity(const std::filesystem::path& folder) {
  const SourceMap sources(folder / "sweep.json");
  const ConfigNode root(read_yaml_file(folder / "sweep.json", sources), sources);
  root.expect_keys({"name", "hash", "source", "combinations", "shard"});
  return {read_name(root.at("name")), read_name(root.at("hash")), read_name(root.at("source")),
          static_cast<int>(read_integer(root.at("combinations"), {0, 1e9, ""})), read_name(root.at("shard"))};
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
