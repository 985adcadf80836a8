// Reading a sweep file: its structure checked key by key, each problem a ConfigError naming the
// file, line, column and key. Whether the techniques accept the values is checked later, combination
// by combination, through load_pipeline (sweep_check.hpp).
#pragma once

#include "bench/sweep.hpp"

#include <filesystem>

namespace aolab {

Sweep load_sweep(const std::filesystem::path& file);

}  // namespace aolab
