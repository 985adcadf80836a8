#include "scene/scene_notes.hpp"

#include <iostream>
#include <mutex>
#include <set>

namespace aolab {

void note_ignored(const std::filesystem::path& file, const std::string& what) {
  static std::mutex mutex;
  static std::set<std::string> noted;
  const std::string note = file.string() + ": note: " + what;
  const std::lock_guard lock(mutex);
  if (noted.insert(note).second) std::cerr << note << "\n";
}

}  // namespace aolab
