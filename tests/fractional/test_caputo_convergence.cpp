// Measured convergence orders of the three schemes at t = 1 (docs/model.md, "Schemes and their orders").
// Expected, for f smooth on (0, 1] with f ~ t^p at t* = 0 (derivation in docs/model.md):
//   L1 and fast: 2 - a (p = 1 is exact);
//   linear:      min(3 - a, p + 1) (p = 1 and p = 2 are exact: f' is then linear).
// The order is the least-squares slope of log(error) against log(h) over the finest four of six
// step sizes h = 1/N, N = 32 ... 1024, on uniform grids and on grids whose first interval is
// 0.37 h (the contact began inside a step).
// Where the theory gives two error terms of distinct orders (linear scheme, p + 1 < 3 - a: the
// start singularity's h^(p+1), whose coefficient is proportional to a, against the newest
// interval's h^(3-a)), the asymptotic order is out of reach before round-off; there the signed
// errors must be explained by C1 h^(p+1) + C2 h^(3-a) fitted over the finest five step sizes
// (within 5% of the terms' size at each).
#include <fmt/core.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "fractional/caputo.hpp"
#include "fractional/mittag_leffler.hpp"

namespace fracdem::fractional {
namespace {

struct TestFunction {
  std::string name;
  double p;                             // behaviour t^p at the start
  std::function<double(double)> f;      // f(t)
  std::function<double(double)> exact;  // D^a f(1) as a function of a
};

std::vector<TestFunction> functions() {
  std::vector<TestFunction> fs;
  for (double p : {1.0, 1.5, 2.0, 3.0})
    fs.push_back({fmt::format("t^{:.1f}", p), p, [p](double t) { return std::pow(t, p); },
                  [p](double a) { return std::tgamma(p + 1.0) * rgamma(p + 1.0 - a); }});
  // D^a sin(w t) = w t^(1-a) E_{2,2-a}(-w^2 t^2)
  const double w = 3.0;
  fs.push_back({"sin(3t)", 1.0, [w](double t) { return std::sin(w * t); },
                [w](double a) { return w * mittag_leffler(2.0, 2.0 - a, -w * w); }});
  return fs;
}

double signed_error_at(Scheme s, double a, const TestFunction& tf, int n, bool partial) {
  // grid on [0, 1]: first interval theta h, then n - 1 intervals of h
  const double theta = partial ? 0.37 : 1.0;
  const double h = 1.0 / (n - 1 + theta);
  const Caputo op(a, s, FastOptions{.step = h});
  History hist;
  op.begin(hist, tf.f(0.0));
  double t = 0.0;
  for (int i = 0; i + 1 < n; ++i) {
    const double hi = i == 0 ? theta * h : h;
    t = i == 0 ? hi : theta * h + i * h;
    op.commit(hist, hi, tf.f(t));
  }
  const double last = n == 1 ? theta * h : h;
  return op.evaluate(hist, last, tf.f(1.0)) - tf.exact(a);
}

// The orders of the leading error terms: one, or two where they compete.
std::vector<double> expected_orders(Scheme s, double a, double p, bool smooth) {
  if (s == Scheme::DirectLinear && !smooth && p + 1.0 < 3.0 - a - 0.15) return {p + 1.0, 3.0 - a};
  if (s == Scheme::DirectLinear) return {smooth ? 3.0 - a : std::min(3.0 - a, p + 1.0)};
  return {2.0 - a};
}

// Least-squares fit e ~ C1 h^q1 + C2 h^q2 weighted by h^-min(q); the largest residual relative
// to the fitted terms' size.
double two_term_misfit(const std::vector<double>& hs, const std::vector<double>& es, double q1, double q2) {
  double a11 = 0, a12 = 0, a22 = 0, b1 = 0, b2 = 0;
  const double qmin = std::min(q1, q2);
  for (std::size_t i = 0; i < hs.size(); ++i) {
    const double w = std::pow(hs[i], -qmin), x1 = std::pow(hs[i], q1) * w, x2 = std::pow(hs[i], q2) * w;
    a11 += x1 * x1, a12 += x1 * x2, a22 += x2 * x2, b1 += x1 * es[i] * w, b2 += x2 * es[i] * w;
  }
  const double det = a11 * a22 - a12 * a12;
  const double c1 = (b1 * a22 - b2 * a12) / det, c2 = (a11 * b2 - a12 * b1) / det;
  double worst = 0.0;
  for (std::size_t i = 0; i < hs.size(); ++i) {
    const double t1 = c1 * std::pow(hs[i], q1), t2 = c2 * std::pow(hs[i], q2);
    worst = std::max(worst, std::abs(es[i] - t1 - t2) / (std::abs(t1) + std::abs(t2)));
  }
  return worst;
}

bool exact_case(Scheme s, const TestFunction& tf) {
  if (tf.name.rfind("sin", 0) == 0) return false;
  return tf.p == 1.0 || (s == Scheme::DirectLinear && tf.p == 2.0);
}

TEST(CaputoConvergence, OrdersMatchTheory) {
  std::printf("%-14s %-5s %-8s %-8s %11s %9s  orders between successive N\n", "scheme", "a", "f", "grid", "expected",
              "measured");
  for (Scheme s : {Scheme::DirectL1, Scheme::DirectLinear, Scheme::Fast}) {
    for (double a : {0.1, 0.5, 0.9}) {
      for (const auto& tf : functions()) {
        for (bool partial : {false, true}) {
          const bool smooth = tf.name.rfind("sin", 0) == 0 || tf.p == 3.0;
          std::vector<double> hs, es;
          for (int n = 32; n <= 1024; n *= 2) {
            hs.push_back(1.0 / n);
            es.push_back(signed_error_at(s, a, tf, n, partial));
          }
          if (exact_case(s, tf)) {
            // exact up to round-off; the fast scheme up to its kernel's bound (test_caputo_fast.cpp)
            const double tol = s == Scheme::Fast ? 1e-9 * std::abs(tf.exact(a)) : 1e-12;
            for (double e : es) EXPECT_LT(std::abs(e), tol) << to_string(s) << " should be exact for " << tf.name;
            continue;
          }
          std::string pairs;
          for (std::size_t i = 1; i < es.size(); ++i)
            pairs += fmt::format(" {:.2f}", std::log(std::abs(es[i - 1] / es[i])) / std::log(2.0));
          // least-squares slope over the finest four
          const std::size_t k0 = hs.size() - 4;
          double mx = 0, my = 0;
          for (std::size_t i = k0; i < hs.size(); ++i) mx += std::log(hs[i]) / 4, my += std::log(std::abs(es[i])) / 4;
          double sxy = 0, sxx = 0;
          for (std::size_t i = k0; i < hs.size(); ++i) {
            const double dx = std::log(hs[i]) - mx;
            sxy += dx * (std::log(std::abs(es[i])) - my), sxx += dx * dx;
          }
          const double order = sxy / sxx;
          const auto want = expected_orders(s, a, tf.p, smooth);
          const std::string label =
              fmt::format("{} a = {} f = {} {}", to_string(s), a, tf.name, partial ? "partial" : "uniform");
          if (want.size() == 1) {
            std::printf("%-14s %-5.1f %-8s %-8s %11.3f %9.3f %s\n", std::string(to_string(s)).c_str(), a,
                        tf.name.c_str(), partial ? "partial" : "uniform", want[0], order, pairs.c_str());
            EXPECT_NEAR(order, want[0], 0.15) << label;
          } else {
            const double misfit =
                two_term_misfit({hs.begin() + 1, hs.end()}, {es.begin() + 1, es.end()}, want[0], want[1]);
            std::printf("%-14s %-5.1f %-8s %-8s %5.2f+%5.2f %9.3f %s (two-term misfit %.3f)\n",
                        std::string(to_string(s)).c_str(), a, tf.name.c_str(), partial ? "partial" : "uniform", want[0],
                        want[1], order, pairs.c_str(), misfit);
            EXPECT_LT(misfit, 0.05) << label;
          }
        }
      }
    }
  }
}

}  // namespace
}  // namespace fracdem::fractional
