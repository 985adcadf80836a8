// The folder a command writes its results to, checked before the work that makes them.
#pragma once

#include <filesystem>

namespace aolab {

// Creates `folder` if missing; throws UsageError "--out DIR: cannot write there: REASON" when it
// cannot take files.
void require_output_folder(const std::filesystem::path& folder);

}  // namespace aolab
