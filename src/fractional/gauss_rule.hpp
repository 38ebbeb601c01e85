#pragma once
// Gauss quadrature of a discrete measure: n points and weights that integrate every polynomial of
// degree below 2n as the measure itself does. The kernel uses it to replace its slowest
// exponentials, which all look alike over a contact's life, by a few (soe_kernel.cpp).
#include <cstddef>
#include <vector>

namespace fracdem::fractional {

struct GaussRule {
  std::vector<double> nodes, weights;  // nodes ascending, weights > 0
};

/// The n-point Gauss rule of the measure sum_i mass[i] delta(x - points[i]) (points in [0, 1],
/// distinct; masses > 0; 1 <= n <= points.size()): by Lanczos on diag(points), fully
/// reorthogonalised, then the Jacobi matrix's eigenvalues by Sturm bisection and the weights from
/// its eigenvectors' first components. Throws std::invalid_argument on arguments outside these.
GaussRule gauss_rule(const std::vector<double>& points, const std::vector<double>& mass, std::size_t n);

}  // namespace fracdem::fractional
