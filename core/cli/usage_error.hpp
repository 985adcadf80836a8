#pragma once

#include <stdexcept>

namespace aolab {

// A malformed command line: printed as one line, exit code 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace aolab
