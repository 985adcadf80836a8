// `--shard I/N`: the combinations whose index is I-1 modulo N, so N machines split a sweep with
// no overlap and no gap, and each shard's share is spread over the whole sweep.
#pragma once

#include <string>

namespace aolab {

struct Shard {
  int index = 1;  // 1..count
  int count = 1;

  bool contains(int combination_index) const { return combination_index % count == index - 1; }
  bool whole() const { return count == 1; }
  std::string str() const { return std::to_string(index) + "/" + std::to_string(count); }
};

}  // namespace aolab
