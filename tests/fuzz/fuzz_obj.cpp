// Wavefront OBJ: any input either loads or throws a SceneError.
#include "fuzz_support.hpp"
#include "scene/obj_loader.hpp"
#include "scene/scene_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path file = aolab::fuzz::write_input(data, size, ".obj");
  try {
    aolab::load_obj(file);
  } catch (const aolab::SceneError&) {
  }
  return 0;
}
