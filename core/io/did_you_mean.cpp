#include "io/did_you_mean.hpp"

#include <algorithm>
#include <numeric>
#include <vector>

namespace aolab {
namespace {

// Levenshtein distance, one row at a time.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), std::size_t{0});
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t substitution = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      diagonal = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, substitution});
    }
  }
  return row[b.size()];
}

std::optional<std::string_view> nearest_by_spelling(std::string_view word,
                                                    std::span<const std::string_view> candidates) {
  // Two edits turn "ao" into almost anything, so short words get less slack.
  const std::size_t max_distance = std::min<std::size_t>(2, word.size() / 2);
  std::optional<std::string_view> best;
  std::size_t best_distance = max_distance + 1;
  for (std::string_view candidate : candidates) {
    const std::size_t distance = edit_distance(word, candidate);
    if (distance < best_distance) {
      best = candidate;
      best_distance = distance;
    }
  }
  return best;
}

std::optional<std::string_view> only_abbreviated(std::string_view word, std::span<const std::string_view> candidates) {
  constexpr std::size_t kMinAbbreviation = 3;
  if (word.size() < kMinAbbreviation) return std::nullopt;
  std::optional<std::string_view> match;
  for (std::string_view candidate : candidates) {
    if (!candidate.starts_with(word)) continue;
    if (match) return std::nullopt;
    match = candidate;
  }
  return match;
}

}  // namespace

std::optional<std::string_view> closest_name(std::string_view word, std::span<const std::string_view> candidates) {
  if (auto spelled = nearest_by_spelling(word, candidates)) return spelled;
  return only_abbreviated(word, candidates);
}

std::string did_you_mean(std::string_view word, std::span<const std::string_view> candidates) {
  const std::optional<std::string_view> guess = closest_name(word, candidates);
  return guess ? " (did you mean '" + std::string(*guess) + "'?)" : "";
}

std::string list_names(std::span<const std::string_view> names) {
  std::string list;
  for (std::string_view name : names) list += (list.empty() ? "" : ", ") + std::string(name);
  return list;
}

}  // namespace aolab
