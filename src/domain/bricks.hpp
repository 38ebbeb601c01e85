#pragma once
// The processes' subdomains: a grid of counts[0] x counts[1] x counts[2] bricks cut across the
// region the particles occupy, each owned by one process (ranks in x-fastest order). On a periodic
// axis the cuts divide the domain's box evenly; on any other they divide the particles' extent at
// the time of the cut (with the insertion regions), and the outermost bricks reach to infinity, so every position has
// one owner.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "fracdem/model.hpp"

namespace fracdem::domain {

struct Bricks {
  std::array<int, 3> counts{1, 1, 1};
  Vec3 lower, upper;  // the region cut
  std::array<bool, 3> periodic{false, false, false};
  // Bricks cut by recursive bisection (domain/balance.hpp) instead of the grid, where `tree` is not
  // empty: tree[0] the root; a node below x[axis] < at goes to `below`, else `above`; a leaf
  // (axis < 0) is rank `below`'s brick, whose bounds are lo[rank], hi[rank] (infinite at an outer
  // side of an axis that is not periodic)
  struct Node {
    int axis = -1;
    double at = 0.0;
    int below = 0, above = 0;
  };
  std::vector<Node> tree;
  std::vector<Vec3> lo, hi;

  int size() const { return tree.empty() ? counts[0] * counts[1] * counts[2] : static_cast<int>(lo.size()); }
  /// The brick's coordinates of a rank in the grid, and back.
  std::array<int, 3> coords(int rank) const;
  int rank_at(const std::array<int, 3>& c) const { return c[0] + counts[0] * (c[1] + counts[1] * c[2]); }
  /// x with each periodic axis wrapped into [lower, upper).
  Vec3 wrap(const Vec3& x) const;
  /// The rank owning position x (a periodic axis wrapped first; a position on a cut goes to the
  /// brick above it).
  int rank_of(const Vec3& x) const;
  /// The bounds of a rank's brick on axis a (infinite at an outer side of an unbounded axis).
  double from(int rank, int a) const;
  double to(int rank, int a) const;
};

/// The grid for n processes over the model's domain's periodic axes and, on any other axis, the
/// extent of the positions x and the insertion regions: the factorisation of n into counts along the model's dimensions
/// whose bricks have the least surface (what a process exchanges with its neighbours grows with it), or the counts
/// given. Returns an empty optional, with `why` set, when the given counts do not multiply to n or
/// cut an axis the model does not have.
std::optional<Bricks> bricks_for(const Model& m, const std::vector<Vec3>& x, int n,
                                 const std::optional<std::array<int, 3>>& given, std::string& why);

}  // namespace fracdem::domain
