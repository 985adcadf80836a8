// Scene files, read and built: any input either builds or throws a ConfigError or SceneError.
#include "fuzz_support.hpp"
#include "io/config_error.hpp"
#include "scene/scene_error.hpp"
#include "scene/scene_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path file = aolab::fuzz::write_input(data, size, ".yaml");
  try {
    aolab::read_scene_file(file).build();
  } catch (const aolab::ConfigError&) {
  } catch (const aolab::SceneError&) {
  }
  return 0;
}
