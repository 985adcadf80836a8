// The one exception config loading throws: a message tied to the place in the config it is about.
#pragma once

#include "io/source_location.hpp"

#include <stdexcept>
#include <string>

namespace aolab {

class ConfigError : public std::runtime_error {
 public:
  // what() reads "<location>: error: <message>", the shape compilers use, so editors can jump to it.
  ConfigError(const SourceLocation& location, const std::string& message);

  const SourceLocation& location() const { return location_; }
  const std::string& message() const { return message_; }

 private:
  SourceLocation location_;
  std::string message_;
};

}  // namespace aolab
