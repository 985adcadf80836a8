// glTF, as JSON (.gltf) or binary (.glb, when the input starts with the magic "glTF"): any input
// either loads or throws a SceneError.
#include "fuzz_support.hpp"
#include "scene/gltf_loader.hpp"
#include "scene/scene_error.hpp"

#include <cstring>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const bool binary = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
  const std::filesystem::path file = aolab::fuzz::write_input(data, size, binary ? ".glb" : ".gltf");
  try {
    aolab::load_gltf(file);
  } catch (const aolab::SceneError&) {
  }
  return 0;
}
