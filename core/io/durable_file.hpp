// Writes that survive a kill -9 or a power cut once they return: data is on disk (fsync), and a
// replaced file is either all old or all new (write aside, then rename).
#pragma once

#include <filesystem>
#include <string_view>

namespace aolab {

void append_durably(const std::filesystem::path& file, std::string_view text);
void replace_durably(const std::filesystem::path& file, std::string_view text);

}  // namespace aolab
