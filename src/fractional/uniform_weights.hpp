#pragma once
// Eq. 8 (L1) on the grid a contact's history has in the engine: the first interval from the
// located begin t* to the end of its step (h0 = theta step, 0 < theta <= 1), then one interval per
// step. Its weights depend on the law (a, step) alone, apart from the first interval's, so they are
// tabulated once per law and a young contact's derivative is one dot product (no powers):
//
//   D^a f(t_m + tau step) = dt^-a / Gamma(2-a) [ (f - f_m) tau^-a
//                              + sum_{j=1}^{m-1} (f_{m-j+1} - f_{m-j}) w_j(tau)
//                              + (f_1 - f_0) g_{m-1+tau}(theta) ],
//   w_j(tau) = (j + tau)^p - (j - 1 + tau)^p,   g_A(theta) = ((A + theta)^p - A^p) / theta,   p = 1 - a.
//
// For tau = 1 and tau = 1/2 (the integrators' own trial increments) every w_j is tabulated; the
// first interval's g_A is a Chebyshev expansion in theta per A (20 terms: below 1e-15 relative for
// A >= 1). Other tau (event location and quadrature) take w_1, w_2 and g exactly, and w_j for
// j >= 3 (smooth in tau on [0, 1]) from a 14-point Chebyshev interpolant per j (below 1e-13).
#include <cstdint>
#include <vector>

#include "fracdem/history.hpp"

namespace fracdem::fractional {

class UniformWeights {
 public:
  UniformWeights() = default;
  /// Weights for contacts of up to `intervals` committed intervals (beyond: the caller compresses).
  UniformWeights(double alpha, double step, std::int64_t intervals);

  std::int64_t intervals() const { return intervals_; }
  /// The bracket above (the sum before dt^-a / Gamma(2-a)) at t_m + trial with trial value f,
  /// 0 < trial <= step, for a history of m <= intervals() committed intervals uniform after the
  /// first (of length h0): f(t*) = f0, fs[l] = f at the end of interval l.
  double sum(std::int64_t m, double h0, double f0, const double* fs, double trial, double f) const;
  double sum(const History& h, double trial, double f) const {
    return sum(static_cast<std::int64_t>(h.h.size()), h.h.empty() ? 0.0 : h.h[0], h.f0, h.f.data(), trial, f);
  }
  /// dt^-a
  double scale() const { return scale_; }
  double step_size() const { return step_; }

 private:
  static constexpr int kFirstTerms = 20, kTailNodes = 14;
  double p_ = 1.0, step_ = 0.0, scale_ = 1.0, half_pow_ = 1.0;  // p = 1 - a; 2^a = (1/2)^-a
  std::int64_t intervals_ = 0;
  std::vector<double> w1_, wh_;  // w_j(1), w_j(1/2), j = 0 .. intervals
  // Chebyshev coefficients of g_A(theta) on theta in [0, 1] for A = m (tau = 1) and A = m - 1/2
  // (tau = 1/2), m = 1 .. intervals: kFirstTerms per m
  std::vector<double> g1_, gh_;
  std::vector<int> g1_terms_, gh_terms_;  // per m: the terms above round-off (fewer as A grows)
  // w_j at the kTailNodes Chebyshev nodes in tau, j = 3 .. intervals, and the nodes' barycentric weights
  std::vector<double> tail_, nodes_, bary_;

  double first(const std::vector<double>& table, const std::vector<int>& terms, std::int64_t m, double theta) const;
  double exact_first(double A, double theta) const;
};

}  // namespace fracdem::fractional
