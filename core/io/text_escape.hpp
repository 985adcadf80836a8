// Text from files and the command line made safe to show or store: names may hold any bytes.
#pragma once

#include <string>
#include <string_view>

namespace aolab {

// `text` with each byte that is not part of a well-formed UTF-8 sequence replaced by U+FFFD, as
// JSON (glTF) requires.
std::string valid_utf8(std::string_view text);

// `text` on one line: newlines, other control bytes and bytes not in well-formed UTF-8 written as
// \n, \t, \r or \xNN, so a message quoting a key or value stays the one line it is meant to be.
std::string one_line(std::string_view text);

}  // namespace aolab
