// Help for names a config got wrong (keys, parameters, plugins, passes, slots, scenes): a guess at
// what was meant, and the list of what was possible.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace aolab {

// The candidate `word` was most likely meant to be: within a small edit distance, or the only
// candidate it abbreviates. None when nothing is close enough to be a helpful guess.
std::optional<std::string_view> closest_name(std::string_view word, std::span<const std::string_view> candidates);

// " (did you mean 'radius'?)" for appending to an error message, or "" when nothing is close.
std::string did_you_mean(std::string_view word, std::span<const std::string_view> candidates);

// "box, bilateral" for "must be one of ..." messages.
std::string list_names(std::span<const std::string_view> names);

}  // namespace aolab
