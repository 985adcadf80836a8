// A folder of this process's own in the system temp folder, for files it must put on disk briefly
// (reloaded plugin copies, generated configs): created by mkdtemp, so its name cannot be guessed and
// only this user can enter it (mode 0700); removed with what is in it when the process exits.
#pragma once

#include <filesystem>

namespace aolab {

// Created on first use; throws std::filesystem::filesystem_error when it cannot be.
const std::filesystem::path& private_folder();

}  // namespace aolab
