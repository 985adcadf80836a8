// Sweep files, read, expanded and each combination's config checked, with the repository's
// configs beside the input (a sweep names them relative to itself): any input either passes or
// throws a ConfigError.
#include "bench/combination.hpp"
#include "bench/sweep_check.hpp"
#include "bench/sweep_file.hpp"
#include "fuzz_support.hpp"
#include "io/config_error.hpp"
#include "scene/builtin_scenes.hpp"

namespace {

void copy_configs_beside_input() {
  static const bool copied = [] {
    for (const auto& entry : std::filesystem::directory_iterator(AOLAB_SOURCE_DIR "/configs"))
      if (entry.path().extension() == ".yaml")
        std::filesystem::copy_file(entry.path(), aolab::fuzz::scratch_folder() / entry.path().filename(),
                                   std::filesystem::copy_options::overwrite_existing);
    return true;
  }();
  (void)copied;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  copy_configs_beside_input();
  const std::filesystem::path file = aolab::fuzz::write_input(data, size, ".yaml");
  try {
    const std::vector<aolab::Combination> combinations = aolab::expand_sweep(aolab::load_sweep(file));
    aolab::check_combinations(combinations, aolab::fuzz::plugins(), aolab::builtin_scene_names());
  } catch (const aolab::ConfigError&) {
  }
  return 0;
}
