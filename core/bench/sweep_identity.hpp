// DIR/sweep.json: which sweep (and which shard of it) a results folder belongs to, so that a
// resumed run continues only its own sweep and merge joins only shards of one sweep.
#pragma once

#include "bench/combination.hpp"
#include "bench/shard.hpp"
#include "bench/sweep.hpp"

#include <filesystem>
#include <span>
#include <string>

namespace aolab {

struct SweepIdentity {
  std::string name;
  std::string hash;    // 16 hex digits over everything that decides the rows (sweep_hash)
  std::string source;  // the sweep file, as given
  int combinations = 0;  // in the whole sweep, every shard together
  std::string shard;     // "2/4", or "all"
};

// FNV-1a over the sweep's settings, the text of each technique's config and every combination key:
// a comment edited in the sweep file keeps the hash, a changed value or config does not.
std::string sweep_hash(const Sweep& sweep, std::span<const Combination> combinations);

// Writes DIR/sweep.json for a new folder; for one that has it, checks that it is the same sweep
// and shard, and throws a ConfigError located at DIR/sweep.json otherwise.
void claim_folder(const std::filesystem::path& folder, const SweepIdentity& identity);

// DIR/sweep.json, as the location of errors about the folder.
SourceLocation identity_location(const std::filesystem::path& folder);

// Throws a ConfigError when DIR/sweep.json is missing or unreadable.
SweepIdentity read_identity(const std::filesystem::path& folder);
void write_identity(const std::filesystem::path& folder, const SweepIdentity& identity);

}  // namespace aolab
