#include "core/nearest.hpp"

#include <algorithm>
#include <numeric>

namespace fracdem::core {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  // Levenshtein, one row
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), std::size_t{0});
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0u : 1u)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::string nearest(std::string_view name, const std::vector<std::string>& candidates) {
  // a name that is the start of exactly one candidate ("verlet" for "verlet-list")
  if (name.size() >= 3) {
    std::string only;
    int count = 0;
    for (const auto& c : candidates)
      if (c.size() > name.size() && c.compare(0, name.size(), name) == 0) only = c, ++count;
    if (count == 1) return only;
  }
  std::string best;
  std::size_t best_d = std::string::npos;
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(name, c);
    if (d < best_d) best_d = d, best = c;
  }
  // close enough: at most a third of the name's letters wrong (and at least one allowed)
  if (best_d == std::string::npos || best_d > std::max<std::size_t>(2, name.size() / 3)) return {};
  return best;
}

}  // namespace fracdem::core
