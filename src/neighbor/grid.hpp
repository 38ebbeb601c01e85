#pragma once
// Linked cells (the paper's choice): particles binned into cells at least as wide as the
// interaction range, so that every partner of a particle is in the 3^d cells around its own.
#include <array>
#include <cstdint>
#include <vector>

#include "neighbor/box.hpp"

namespace fracdem::neighbor {

class Grid {
 public:
  /// Bin positions x into cells of width >= `width` (the domain on periodic axes, the particles'
  /// bounding box on the others; no more than ~4 cells per particle in all).
  void build(const Box& box, const std::vector<Vec3>& x, double width);

  std::int64_t cells() const { return static_cast<std::int64_t>(n_[0]) * n_[1] * n_[2]; }
  std::array<int, 3> dims() const { return n_; }
  int coord(const Vec3& p, int k) const;  // cell coordinate of p on axis k
  std::int32_t cell_of(std::size_t i) const { return cell_of_[i]; }
  /// The particles in cell c: order()[start(c) .. start(c + 1)).
  std::int32_t start(std::int64_t c) const { return start_[c]; }
  const std::vector<std::int32_t>& order() const { return order_; }
  /// The distinct cells around cell coordinates c0 of position p (the 3^d stencil, clipped and
  /// wrapped; beyond a sheared box's gradient faces, around p's place in the displaced image);
  /// returns how many were written to out.
  int stencil(const int c0[3], std::int32_t out[27], const Vec3& p) const;

 private:
  const Box* box_ = nullptr;
  std::array<int, 3> n_{1, 1, 1};
  std::array<double, 3> lo_{0, 0, 0}, size_{1, 1, 1};
  std::vector<std::int32_t> start_, order_, cell_of_, fill_;
};

}  // namespace fracdem::neighbor
