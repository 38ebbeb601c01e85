#include "fractional/soe_kernel.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace fracdem::fractional {
namespace {

// The bound the kernel reports holds between and beyond its own check points: probe random t.
TEST(SoeKernel, RelativeErrorBoundHoldsOnRandomPoints) {
  std::mt19937_64 rng(7);
  for (double a : {0.0, 0.05, 0.3, 0.5, 0.7, 0.95, 1.0}) {
    for (double tol : {1e-6, 1e-9, 1e-12}) {
      const double step = 2e-6;
      const SoeKernel k(a, step, tol, 1e9);
      EXPECT_LE(k.max_relative_error(), tol);
      std::uniform_real_distribution<double> y(0.0, std::log(1e9));
      double worst = 0.0;
      for (int i = 0; i < 4000; ++i) {
        const double t = step * std::exp(y(rng));
        worst = std::max(worst, std::abs(k.evaluate(t) - std::pow(t, -a)) / std::pow(t, -a));
      }
      EXPECT_LE(worst, 1.05 * tol) << "a = " << a << " tol = " << tol;
    }
  }
}

TEST(SoeKernel, LimitsAreExactConstants) {
  // a = 0: t^0 = 1 is the constant alone, with no exponentials left
  const SoeKernel k0(0.0, 1e-6, 1e-9, 1e9);
  EXPECT_EQ(k0.constant(), 1.0);
  for (std::size_t j = 0; j < k0.size(); ++j) EXPECT_EQ(k0.weight(j), 0.0);
}

TEST(SoeKernel, NodeCountGrowsLogarithmicallyWithHorizon) {
  const SoeKernel k6(0.5, 1e-6, 1e-9, 1e6), k9(0.5, 1e-6, 1e-9, 1e9), k12(0.5, 1e-6, 1e-9, 1e12);
  const double per_decade_a = (double(k9.size()) - double(k6.size())) / 3.0;
  const double per_decade_b = (double(k12.size()) - double(k9.size())) / 3.0;
  EXPECT_GT(per_decade_a, 2.0);
  EXPECT_NEAR(per_decade_a, per_decade_b, 1.0);  // linear in log T: O(log) memory
  EXPECT_LT(k9.size(), 130u);
}

// The slowest exponentials (s T below one: nearly constant over the whole horizon) are a Gauss rule
// of a few nodes, in place of the trapezoidal rule's nodes down to its lower cut-off, one per h in
// log s, and its constant; the bound holds with them (above).
TEST(SoeKernel, SlowestNodesAreAFewGaussNodes) {
  for (double a : {0.05, 0.5, 0.95}) {
    for (double tol : {1e-5, 1e-9}) {
      const double step = 2e-6, T = 1e9 * step;
      const SoeKernel k(a, step, tol, 1e9);
      std::size_t slow = 0;
      for (std::size_t j = 0; j < k.size(); ++j) slow += k.node(j) * T < 1.0 ? 1 : 0;
      EXPECT_EQ(k.constant(), 0.0) << "a = " << a;
      EXPECT_GE(slow, 1u);
      EXPECT_LE(slow, tol < 1e-6 ? 6u : 4u) << "a = " << a << " tol = " << tol;
    }
  }
}

TEST(SoeKernel, RejectsBadArguments) {
  EXPECT_THROW(SoeKernel(-0.1, 1e-6, 1e-9, 1e9), std::invalid_argument);
  EXPECT_THROW(SoeKernel(0.5, 0.0, 1e-9, 1e9), std::invalid_argument);
  EXPECT_THROW(SoeKernel(0.5, 1e-6, 0.1, 1e9), std::invalid_argument);
  EXPECT_THROW(SoeKernel(0.5, 1e-6, 1e-9, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace fracdem::fractional
