#pragma once
// Suggestions for misspelt names ("did you mean ...?").
#include <cstddef>
#include <span>
#include <string_view>

namespace polycrack {

// Optimal string alignment distance (Levenshtein plus adjacent transposition, each costing 1),
// case-insensitive: "widht" -> "width" is 1.
std::size_t editDistance(std::string_view a, std::string_view b);

// The candidate nearest to `name`, or "" when none is near enough to be a plausible misspelling
// (distance above max(2, |name| / 3)). Ties go to the earlier candidate.
std::string_view nearestName(std::string_view name, std::span<const std::string_view> candidates);

}  // namespace polycrack
