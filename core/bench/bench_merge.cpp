#include "bench/bench_merge.hpp"

#include "bench/results_store.hpp"
#include "bench/sweep_identity.hpp"
#include "io/config_error.hpp"

#include <algorithm>
#include <cstdlib>
#include <map>

namespace aolab {
namespace {

SweepIdentity common_identity(std::span<const std::filesystem::path> shards) {
  const SweepIdentity first = read_identity(shards.front());
  for (const std::filesystem::path& shard : shards.subspan(1)) {
    const SweepIdentity other = read_identity(shard);
    if (other.hash != first.hash)
      throw ConfigError(identity_location(shard), "sweep '" + other.name + "' (hash " + other.hash + ") is not the sweep of " +
                                                  shards.front().string() + " ('" + first.name + "', hash " +
                                                  first.hash + "): only shards of one sweep merge");
  }
  return first;
}

}  // namespace

MergeOutcome merge_results(std::span<const std::filesystem::path> shards, const std::filesystem::path& out) {
  SweepIdentity identity = common_identity(shards);
  std::error_code error;
  if (std::filesystem::exists(out / "results.jsonl", error))
    throw ConfigError({(out / "results.jsonl").string(), 0, 0, {}}, "already holds results: merge into a new folder");
  std::filesystem::create_directories(out);
  std::map<int, ResultRow> rows;  // by combination index: sweep order
  std::map<std::string, std::filesystem::path> source_of;
  for (const std::filesystem::path& shard : shards) {
    const ResultsStore store(shard);
    for (const ResultRow& row : store.rows()) {
      const auto [earlier, added] = source_of.emplace(row.text("key"), shard);
      if (!added)
        throw ConfigError(identity_location(shard), "combination '" + row.text("key") + "' is also in " +
                                                    earlier->second.string() + ": each shard may be given once");
      rows.emplace(std::atoi(row.text("index").c_str()), row);
    }
    if (std::filesystem::exists(shard / "images"))
      std::filesystem::copy(shard / "images", out / "images",
                            std::filesystem::copy_options::recursive | std::filesystem::copy_options::overwrite_existing);
  }
  identity.shard = "all";
  write_identity(out, identity);
  ResultsStore merged(out);
  for (auto& [index, row] : rows) merged.append(std::move(row));
  return {static_cast<int>(rows.size()), identity.combinations};
}

}  // namespace aolab
