// What `aolab stability` writes: DIR/stability.json, DIR/stability.csv and, under DIR/images/, the
// worst frame of each measure beside its reference.
#pragma once

#include "stability/stability_run.hpp"

#include <filesystem>
#include <vector>

namespace aolab {

// {"techniques": [{"config", "plugin", "jitter": {...}, "orbit": {...}, "cases": {"halo": {"edge":
// {...}, ...}, ...}}]}; a number that is not finite is null.
void write_stability_json(const std::filesystem::path& file, const std::vector<TechniqueStability>& techniques);

// One row per technique and case run: config, plugin, case, run, then every number any row has.
void write_stability_csv(const std::filesystem::path& file, const std::vector<TechniqueStability>& techniques);

// images/<config stem>/<case>-<run>.png and <case>-<run>.reference.png (sky black).
void write_stability_images(const std::filesystem::path& folder, const TechniqueStability& technique);

}  // namespace aolab
