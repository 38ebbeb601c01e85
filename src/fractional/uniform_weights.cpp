#include "fractional/uniform_weights.hpp"

#include <cmath>
#include <numbers>

namespace fracdem::fractional {
namespace {

// (u + len)^p - u^p without cancellation, u > 0
double power_difference(double u, double len, double p) { return std::pow(u, p) * std::expm1(p * std::log1p(len / u)); }

// sum_{k<n} c_k T_k(x) by Clenshaw's recurrence
double clenshaw(const double* c, int n, double x) {
  double b1 = 0.0, b2 = 0.0;
  for (int k = n - 1; k >= 1; --k) {
    const double b0 = 2.0 * x * b1 - b2 + c[k];
    b2 = b1, b1 = b0;
  }
  return x * b1 - b2 + c[0];
}

}  // namespace

double UniformWeights::exact_first(double A, double theta) const {
  return std::pow(A, p_) * std::expm1(p_ * std::log1p(theta / A)) / theta;
}

UniformWeights::UniformWeights(double alpha, double step, std::int64_t intervals)
    : p_(1.0 - alpha),
      step_(step),
      scale_(std::pow(step, -alpha)),
      half_pow_(std::pow(2.0, alpha)),
      intervals_(intervals) {
  const auto n = static_cast<std::size_t>(intervals);
  w1_.resize(n + 1), wh_.resize(n + 1);
  w1_[0] = 1.0, wh_[0] = std::pow(0.5, p_);  // the trial interval's own: tau^p (its tau^-a is apart)
  for (std::size_t j = 1; j <= n; ++j) {
    const double jd = static_cast<double>(j);
    w1_[j] = power_difference(jd, 1.0, p_);
    wh_[j] = power_difference(jd - 0.5, 1.0, p_);
  }
  // g_A(theta) for the first interval: Chebyshev coefficients from values at the first-kind nodes
  // (in extended precision, so that the coefficients' own round-off lies below the truncation)
  using ld = long double;
  const ld pi = 3.14159265358979323846264338327950288L, pl = static_cast<ld>(1.0 - alpha);
  ld cosines[kFirstTerms][kFirstTerms];  // cos(pi q (k + 1/2) / N)
  for (int q = 0; q < kFirstTerms; ++q)
    for (int k = 0; k < kFirstTerms; ++k) cosines[q][k] = std::cos(pi * q * (k + 0.5L) / kFirstTerms);
  const auto expand = [&](double A, double* c, int& terms) {
    ld v[kFirstTerms];
    for (int k = 0; k < kFirstTerms; ++k) {
      const ld theta = 0.5L * (cosines[1][k] + 1.0L);
      v[k] = std::pow(static_cast<ld>(A), pl) * std::expm1(pl * std::log1p(theta / A)) / theta;
    }
    for (int q = 0; q < kFirstTerms; ++q) {
      ld s = 0.0L;
      for (int k = 0; k < kFirstTerms; ++k) s += v[k] * cosines[q][k];
      c[q] = static_cast<double>(s * (q == 0 ? 1.0L : 2.0L) / kFirstTerms);
    }
    // the series converges like (2A + 1 + sqrt((2A+1)^2 - 1))^-q: drop the terms at the level of
    // the values' own round-off
    terms = kFirstTerms;
    while (terms > 1 && std::abs(c[terms - 1]) < 1e-17 * std::abs(c[0])) --terms;
  };
  g1_.assign((n + 1) * kFirstTerms, 0.0), gh_.assign((n + 1) * kFirstTerms, 0.0);
  g1_terms_.assign(n + 1, kFirstTerms), gh_terms_.assign(n + 1, kFirstTerms);
  for (std::size_t m = 1; m <= n; ++m) {
    expand(static_cast<double>(m), g1_.data() + m * kFirstTerms, g1_terms_[m]);
    if (m >= 2) expand(static_cast<double>(m) - 0.5, gh_.data() + m * kFirstTerms, gh_terms_[m]);
  }
  // w_j(tau), j >= 3, at the Chebyshev nodes of [0, 1] (first kind), with barycentric weights
  nodes_.resize(kTailNodes), bary_.resize(kTailNodes);
  for (int q = 0; q < kTailNodes; ++q) {
    const double angle = std::numbers::pi * (q + 0.5) / kTailNodes;
    nodes_[q] = 0.5 * (std::cos(angle) + 1.0);
    bary_[q] = (q % 2 == 0 ? 1.0 : -1.0) * std::sin(angle);
  }
  tail_.assign((n + 1) * kTailNodes, 0.0);
  for (std::size_t j = 3; j <= n; ++j)
    for (int q = 0; q < kTailNodes; ++q)
      tail_[j * kTailNodes + q] = power_difference(static_cast<double>(j) - 1.0 + nodes_[q], 1.0, p_);
}

double UniformWeights::first(const std::vector<double>& table, const std::vector<int>& terms, std::int64_t m,
                             double theta) const {
  return clenshaw(table.data() + static_cast<std::size_t>(m) * kFirstTerms, terms[m], 2.0 * theta - 1.0);
}

double UniformWeights::sum(std::int64_t m, double h0, double f0, const double* fs, double trial, double f) const {
  const double fm = m > 0 ? fs[m - 1] : f0;
  if (m == 0) return (f - fm) * std::pow(trial / step_, -(1.0 - p_));  // only the trial interval
  const double theta = h0 / step_;
  const auto df = [&](std::int64_t l) { return fs[l] - (l > 0 ? fs[l - 1] : f0); };
  double s = 0.0;
  if (trial == step_ || trial == 0.5 * step_) {
    // the integrators' own increments: every weight tabulated. A vectorised reduction: its order
    // is the compiled loop's, the same on every call and thread
    const bool whole = trial == step_;
    const double* w = (whole ? w1_ : wh_).data() + m;  // w[-l] = w_(m-l)
    double acc = 0.0;
#pragma omp simd reduction(+ : acc)
    for (std::int64_t l = 1; l < m; ++l) acc += (fs[l] - fs[l - 1]) * w[-l];
    s = (f - fm) * (whole ? 1.0 : half_pow_) + acc;
    const double g =
        whole ? first(g1_, g1_terms_, m, theta)
              : (m >= 2 ? first(gh_, gh_terms_, m, theta) : exact_first(static_cast<double>(m) - 0.5, theta));
    return s + df(0) * g;
  }
  // any other increment: the newest two intervals and the first exactly, the rest interpolated
  const double tau = trial / step_;
  const double tp = std::pow(tau, p_), t1 = std::pow(1.0 + tau, p_);
  s = (f - fm) * (tp / tau);
  if (m >= 2) s += df(m - 1) * (t1 - tp);
  if (m >= 3) s += df(m - 2) * (std::pow(2.0 + tau, p_) - t1);
  if (m >= 4) {
    double ell[kTailNodes], den = 0.0;
    for (int q = 0; q < kTailNodes; ++q) {
      const double d = tau - nodes_[q];
      if (d == 0.0) {  // on a node: its values exactly
        for (int r = 0; r < kTailNodes; ++r) ell[r] = r == q ? 1.0 : 0.0;
        den = 1.0;
        break;
      }
      ell[q] = bary_[q] / d;
      den += ell[q];
    }
    double tail = 0.0;
    for (std::int64_t l = m - 3; l >= 1; --l) {
      const double* wj = tail_.data() + static_cast<std::size_t>(m - l) * kTailNodes;
      double w = 0.0;
      for (int q = 0; q < kTailNodes; ++q) w += ell[q] * wj[q];
      tail += df(l) * w;
    }
    s += tail / den;
  }
  return s + df(0) * exact_first(static_cast<double>(m - 1) + tau, theta);
}

}  // namespace fracdem::fractional
