#include "deixis/common/names.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace deixis {

std::size_t name_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string name_hint(const std::string& word, const std::vector<std::string>& known) {
  if (known.empty()) return "";
  std::string best;
  std::size_t below = std::max<std::size_t>(3, word.size() / 3);
  for (const auto& k : known)
    if (const auto d = name_distance(word, k); d < below) below = d, best = k;
  if (best.empty() && !word.empty()) {
    std::vector<std::string> starts;
    for (const auto& k : known)
      if (k.rfind(word, 0) == 0) starts.push_back(k);
    if (starts.size() == 1) best = starts.front();
  }
  if (!best.empty()) return fmt::format(" (did you mean '{}'?)", best);
  std::string list;
  for (std::size_t i = 0; i < known.size() && i < 12; ++i) list += (i ? ", " : "") + known[i];
  return fmt::format(" (known: {}{})", list, known.size() > 12 ? ", ..." : "");
}

}  // namespace deixis
