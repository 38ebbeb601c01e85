#pragma once
// Candidate pairs for contact detection: every pair whose surface gap is below `reach`,
//   |x_j - x_i| < r_i + r_j + reach   (minimum image on periodic axes),
// as (i, j) with i < j, sorted. Linked cells (the paper's choice) or O(N^2) brute force.
#include <cstdint>
#include <vector>

#include "fracdem/model.hpp"

namespace fracdem::neighbor {

struct Pair {
  std::int32_t i, j;
  friend bool operator==(const Pair&, const Pair&) = default;
};

/// x_b - x_a on the model's periodic axes' minimum image.
Vec3 separation(const Model& m, const Vec3& xa, const Vec3& xb);
/// Wrap a position into the domain on periodic axes.
Vec3 wrap(const Model& m, Vec3 x);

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
