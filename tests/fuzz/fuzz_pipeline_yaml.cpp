// Pipeline configs through load_pipeline, against the build's plugins: any input either loads or
// throws a ConfigError; anything else (a crash, another exception) is a finding.
#include "fuzz_support.hpp"
#include "io/config_error.hpp"
#include "pipeline/pipeline_config.hpp"
#include "scene/builtin_scenes.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path file = aolab::fuzz::write_input(data, size, ".yaml");
  try {
    aolab::load_pipeline(file, {}, aolab::fuzz::plugins(), aolab::builtin_scene_names());
  } catch (const aolab::ConfigError&) {
  }
  return 0;
}
