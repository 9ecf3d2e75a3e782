#pragma once
/// "did you mean ...?" for unknown keys, names, metrics and choices in every input message.
#include <string>
#include <vector>

namespace touchdown {

/// Optimal-string-alignment edit distance (insert, delete, substitute, transpose adjacent).
int EditDistance(const std::string& a, const std::string& b);

/// The candidate closest to `word` if it is close enough to be a plausible typo, else "".
/// Case-insensitive equality counts as closest.
std::string ClosestMatch(const std::string& word, const std::vector<std::string>& candidates);

/// "did you mean 'x'?" or "" when nothing is close.
std::string DidYouMeanHint(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace touchdown
