// Error messages with the source lines they point at: each line of a message that begins with
// `file:line:` (a mapped shader log, a config error) is followed by that line of the file, indented.
#pragma once

#include <string>
#include <string_view>

namespace aolab {

// Lines whose file cannot be read, or has no such line, are left as they are.
std::string with_source_lines(std::string_view message);

}  // namespace aolab
