// One entry of the reference cache: a text header naming what it was computed for and the
// checksum of its data, then the visibility as 32-bit floats in this machine's byte order, rows
// bottom to top. Nothing in a read entry is trusted before it has been checked.
#pragma once

#include "image/image.hpp"
#include "reference/reference_ao.hpp"

#include <string>
#include <string_view>
#include <variant>

namespace aolab {

// What an entry was computed for, as its header's lines: the cache key, the product (reference or
// screen-space-limit), the size, rays, radius, falloff and, for the limit, thickness, march step,
// layer count and, with two layers, the second layer's min_separation.
// Two requests with equal labels want the same entry.
struct EntryLabel {
  std::string lines;
  bool operator==(const EntryLabel&) const = default;
};
EntryLabel entry_label(std::string_view key, const ReferenceSettings& settings, int width, int height);

// The whole file: header, then data.
std::string encode_entry(const EntryLabel& label, const Image& visibility);

// What is wrong with an entry, in a few words ("checksum mismatch: the data changed after it was
// written").
struct EntryProblem {
  std::string what;
};

// Checks `bytes`, an entry stored under `key`: the header's format and key, that it was computed
// for `expected` (when given), the data's length against the header's size, the checksum, and that
// every value is a visibility in [0, 1] or kNoGeometry. The visibility, or the first problem found.
std::variant<Image, EntryProblem> decode_entry(std::string_view bytes, std::string_view key,
                                               const EntryLabel* expected = nullptr);

}  // namespace aolab
