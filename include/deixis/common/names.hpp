#pragma once
// Hints for a name that is not known (a start, goal, landmark, set, environment, option).
#include <string>
#include <vector>

namespace deixis {

// Edit distance (insertions, deletions, substitutions).
std::size_t name_distance(const std::string& a, const std::string& b);
// " (did you mean 'X'?)" for the known name nearest to `word` (or the only one
// it begins), else " (known: a, b, c)" for up to 12 names, else "".
std::string name_hint(const std::string& word, const std::vector<std::string>& known);

}  // namespace deixis
