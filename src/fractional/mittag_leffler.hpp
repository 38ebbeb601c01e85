#pragma once
// The two-parameter Mittag-Leffler function, the kernel of the fractional law's exact solutions
// (docs/model.md, "The exact solution") and of `fracdem calibrate`.

namespace fracdem::fractional {

/// E_{alpha,beta}(z) = sum_{k>=0} z^k / Gamma(alpha k + beta), for real z <= 0.
/// Preconditions: 0 < alpha <= 2, beta real, z <= 0 and finite (std::domain_error otherwise).
/// Accuracy (tests/fractional/test_mittag_leffler.cpp, against 20-digit references):
/// relative 1e-12, or absolute 1e-14 near the zeros, for |z|^(1/alpha) <= 100.
double mittag_leffler(double alpha, double beta, double z);

/// 1/Gamma(x), zero at the poles x = 0, -1, -2, ...
double rgamma(double x);

}  // namespace fracdem::fractional
