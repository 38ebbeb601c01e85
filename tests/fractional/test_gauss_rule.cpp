#include "fractional/gauss_rule.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

namespace fracdem::fractional {
namespace {

double moment(const std::vector<double>& x, const std::vector<double>& w, int p) {
  double s = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) s += w[i] * std::pow(x[i], p);
  return s;
}

// A measure like the kernel's slowest nodes: an atom at 0 and points spread over decades, with
// random masses. The n-point rule reproduces its moments of degree below 2n (brute force; to 1e-11,
// the rounding of ten nodes over six decades), and that of degree 2n less Gauss's remainder.
TEST(GaussRule, IntegratesPolynomialsBelowDegreeTwoNExactly) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.5, 2.0);
  std::vector<double> x{0.0}, w{u(rng)};
  for (int i = 0; i < 24; ++i) x.push_back(std::pow(10.0, -0.25 * (23 - i))), w.push_back(u(rng) * x.back());
  for (std::size_t n = 1; n <= 10; ++n) {
    const GaussRule r = gauss_rule(x, w, n);
    ASSERT_EQ(r.nodes.size(), n);
    for (std::size_t k = 0; k < n; ++k) {
      EXPECT_GT(r.nodes[k], 0.0);  // inside the support's hull
      EXPECT_LT(r.nodes[k], 1.0);
      EXPECT_GT(r.weights[k], 0.0);
      if (k > 0) {
        EXPECT_GT(r.nodes[k], r.nodes[k - 1]);
      }
    }
    for (int p = 0; p < static_cast<int>(2 * n); ++p)
      EXPECT_NEAR(moment(r.nodes, r.weights, p), moment(x, w, p), 1e-11 * moment(x, w, p)) << "n " << n << " p " << p;
    // degree 2n: the rule falls short by Gauss's remainder, the measure's integral of
    // prod_k (x - node_k)^2 (a monic polynomial of degree 2n that the rule sends to zero)
    double remainder = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      double q = 1.0;
      for (double node : r.nodes) q *= (x[i] - node) * (x[i] - node);
      remainder += w[i] * q;
    }
    const int p = static_cast<int>(2 * n);
    EXPECT_GT(remainder, 0.0);
    EXPECT_NEAR(moment(r.nodes, r.weights, p), moment(x, w, p) - remainder, 1e-11 * moment(x, w, p)) << "n " << n;
  }
}

// Three equal masses at 0, 1/2, 1: the two-point rule is 1/2 -+ sqrt(1/6) with weights 3/2 (by
// symmetry, and the second central moment 1/2 = 3 d^2).
TEST(GaussRule, TwoPointsOfThreeEqualMassesByHand) {
  const GaussRule r = gauss_rule({0.0, 0.5, 1.0}, {1.0, 1.0, 1.0}, 2);
  EXPECT_NEAR(r.nodes[0], 0.5 - std::sqrt(1.0 / 6.0), 1e-15);
  EXPECT_NEAR(r.nodes[1], 0.5 + std::sqrt(1.0 / 6.0), 1e-15);
  EXPECT_NEAR(r.weights[0], 1.5, 1e-14);
  EXPECT_NEAR(r.weights[1], 1.5, 1e-14);
}

// As many nodes as points: the rule is the measure itself.
TEST(GaussRule, AsManyNodesAsPointsIsTheMeasure) {
  const std::vector<double> x{1e-6, 1e-3, 0.02, 0.3, 1.0}, w{0.1, 2.0, 0.5, 1.5, 0.7};
  const GaussRule r = gauss_rule(x, w, x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    EXPECT_NEAR(r.nodes[i], x[i], std::max(1e-13 * x[i], 1e-15));
    EXPECT_NEAR(r.weights[i], w[i], 1e-11 * w[i]);
  }
}

TEST(GaussRule, RejectsBadArguments) {
  EXPECT_THROW(gauss_rule({0.1, 0.5}, {1.0, 1.0}, 3), std::invalid_argument);
  EXPECT_THROW(gauss_rule({0.1, 0.5}, {1.0, 1.0}, 0), std::invalid_argument);
  EXPECT_THROW(gauss_rule({0.1, 1.5}, {1.0, 1.0}, 1), std::invalid_argument);
  EXPECT_THROW(gauss_rule({0.1, 0.5}, {1.0, 0.0}, 1), std::invalid_argument);
  EXPECT_THROW(gauss_rule({0.5, 0.5}, {1.0, 1.0}, 2), std::invalid_argument);
  EXPECT_THROW(gauss_rule({0.1, 0.5}, {1.0, HUGE_VAL}, 1), std::invalid_argument);
  EXPECT_THROW(gauss_rule({0.1, 0.5}, {1.7e308, 1.7e308}, 1), std::invalid_argument);
}

}  // namespace
}  // namespace fracdem::fractional
