#pragma once
// "Did you mean ...": the closest candidate by edit distance, for messages
// about misspelt keys and choices (after preCICE's hintFor).

#include <optional>
#include <string>
#include <vector>

namespace rotorship::casefile {

/// Levenshtein distance (insert, delete, substitute: cost 1 each).
std::size_t edit_distance(const std::string& a, const std::string& b);

/// The closest candidate if it is near enough to be a plausible typo:
/// distance <= max(2, |word| / 3).
std::optional<std::string> closest_match(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace rotorship::casefile
