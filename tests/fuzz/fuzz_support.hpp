// Shared by the fuzz targets: the fuzzer's bytes as a file (every loader aolab has reads from a
// path), in a scratch folder of this process, and the build's plugins.
#pragma once

#include "plugin/plugin_registry.hpp"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string_view>

namespace aolab::fuzz {

const std::filesystem::path& scratch_folder();

// Writes the input over scratch_folder()/input<extension> and returns that file.
std::filesystem::path write_input(const std::uint8_t* data, std::size_t size, std::string_view extension);

const PluginRegistry& plugins();  // the build's plugins, loaded once

}  // namespace aolab::fuzz
