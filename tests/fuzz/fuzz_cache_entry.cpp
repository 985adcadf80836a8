// Reference cache entries: any bytes either decode to an image of the header's size whose values
// are all visibilities or the sky marker, or give a problem; nothing else.
#include "metrics/error_metrics.hpp"
#include "reference/cache_entry.hpp"

#include <cstdint>
#include <cstdlib>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  // The key the input names, so that inputs get past the key check to the rest.
  const std::size_t at = bytes.find("\nkey ");
  const std::string_view key = at == std::string_view::npos ? "" : bytes.substr(at + 5, bytes.find('\n', at + 5) - at - 5);
  const auto decoded = aolab::decode_entry(bytes, key);
  if (const auto* image = std::get_if<aolab::Image>(&decoded)) {
    if (image->pixels.size() != static_cast<std::size_t>(image->width) * image->height) std::abort();
    for (float value : image->pixels)
      if (value != aolab::kNoGeometry && !(value >= 0.0f && value <= 1.0f)) std::abort();
  }
  return 0;
}
