// `aolab bench merge`: the rows of shard folders of one sweep joined into one folder, in sweep
// order, with their images, as if one machine had run them all.
#pragma once

#include <filesystem>
#include <span>

namespace aolab {

struct MergeOutcome {
  int rows = 0;
  int combinations = 0;  // in the whole sweep: more than rows when shards are missing or unfinished
};

// Throws ConfigError when a folder is not a sweep folder, when the folders hold different sweeps,
// when two hold the same combination, or when `out` already holds results.
MergeOutcome merge_results(std::span<const std::filesystem::path> shards, const std::filesystem::path& out);

}  // namespace aolab
