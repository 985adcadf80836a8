// PFM images: any input either reads or throws std::runtime_error naming the file.
#include "fuzz_support.hpp"
#include "image/image.hpp"

#include <stdexcept>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path file = aolab::fuzz::write_input(data, size, ".pfm");
  try {
    aolab::read_pfm(file);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
