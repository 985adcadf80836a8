// FNV-1a, 64 bits: a content hash for cache keys and sweep identities, stable across runs and
// machines of one byte order. Not for anything adversarial.
#pragma once

#include <cstdint>
#include <cstdio>
#include <span>
#include <string>
#include <string_view>

namespace aolab {

class ContentHash {
 public:
  // The bytes of `values`, as they lie in memory.
  template <class T>
  ContentHash& add_bytes(std::span<const T> values) {
    const auto* bytes = reinterpret_cast<const unsigned char*>(values.data());
    for (std::size_t i = 0; i < values.size_bytes(); ++i) mix(bytes[i]);
    return *this;
  }
  template <class T>
  ContentHash& add_value(const T& value) {
    return add_bytes(std::span<const T>(&value, 1));
  }
  // A text and a separator after it, so that "ab" + "c" differs from "a" + "bc".
  ContentHash& add(std::string_view text) {
    add_bytes(std::span(text));
    mix(0xff);
    return *this;
  }

  std::string hex() const {
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash_));
    return text;
  }

 private:
  void mix(unsigned char byte) { hash_ = (hash_ ^ byte) * 0x100000001b3ull; }

  std::uint64_t hash_ = 0xcbf29ce484222325ull;
};

}  // namespace aolab
