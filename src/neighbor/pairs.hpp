#pragma once
// Candidate pairs for contact detection: every pair whose surface gap is below `reach`,
//   |x_j - x_i| < r_i + r_j + reach   (minimum image on periodic axes),
// as (i, j) with i < j, sorted. Linked cells (the paper's choice) or O(N^2) brute force.
#include <cmath>
#include <cstdint>
#include <vector>

#include "fracdem/model.hpp"

namespace fracdem::neighbor {

struct Pair {
  std::int32_t i, j;
  friend bool operator==(const Pair&, const Pair&) = default;
};

/// x_b - x_a on the model's periodic axes' minimum image (inline: it is in every pair loop).
/// Wrap a position into the domain on periodic axes.
inline Vec3 separation(const Model& m, const Vec3& xa, const Vec3& xb) {
  Vec3 d = xb - xa;
  for (int k = 0; k < m.dim; ++k) {
    if (!m.domain.periodic[k]) continue;
    const double len = m.domain.upper[k] - m.domain.lower[k];
    // positions are kept in the box, so one image shift is all it takes (the general formula
    // is for anything farther)
    if (d[k] > 0.5 * len)
      d[k] -= len;
    else if (d[k] < -0.5 * len)
      d[k] += len;
    if (!(std::abs(d[k]) <= 0.5 * len)) d[k] -= len * std::round(d[k] / len);
  }
  return d;
}

inline Vec3 wrap(const Model& m, Vec3 x) {
  for (int k = 0; k < m.dim; ++k) {
    if (!m.domain.periodic[k]) continue;
    const double lo = m.domain.lower[k], len = m.domain.upper[k] - lo;
    if (x[k] >= lo && x[k] < lo + len) continue;
    if (x[k] < lo && x[k] >= lo - len)
      x[k] += len;
    else if (x[k] >= lo + len && x[k] < lo + 2.0 * len)
      x[k] -= len;
    else
      x[k] -= len * std::floor((x[k] - lo) / len);
    if (x[k] >= lo + len || x[k] < lo) x[k] = lo;  // rounding of the shift
  }
  return x;
}

/// Linked cells: cells at least as wide as the largest interaction range, 3^d stencil.
void cell_pairs(const Model& m, const std::vector<Vec3>& x, double reach, std::vector<Pair>& out);
/// Every pair tested: the reference the cells are checked against.
void brute_pairs(const Model& m, const std::vector<Vec3>& x, double reach, std::vector<Pair>& out);

/// A Verlet list with skin: the cell pairs within `skin`, valid until some particle has moved
/// more than skin / 2 since the build (then no pair can have come into contact unlisted).
class VerletList {
 public:
  /// Rebuild when the list can no longer be trusted for positions x; returns whether it rebuilt.
  bool update(const Model& m, const std::vector<Vec3>& x, double skin);
  const std::vector<Pair>& pairs() const { return pairs_; }
  std::int64_t builds() const { return builds_; }

 private:
  std::vector<Pair> pairs_;
  std::vector<Vec3> x_built_;
  double skin_ = -1.0;
  std::int64_t builds_ = 0;
};

}  // namespace fracdem::neighbor
