#include "io/config_error.hpp"

namespace aolab {

ConfigError::ConfigError(const SourceLocation& location, const std::string& message)
    : std::runtime_error(location.str() + ": error: " + message), location_(location), message_(message) {}

}  // namespace aolab
