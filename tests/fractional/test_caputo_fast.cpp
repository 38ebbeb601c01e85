// The fast scheme against direct L1 on the same grid over 10^6 steps (docs/model.md, "Schemes and their orders").
// Bound (caputo_fast.cpp): |D_fast - D_L1| <= eps_K * L1[g], where g is the total variation of f
// (g' = |f'|), so L1[g] = 1/Gamma(1-a) sum_l |q_l| int (t-s)^(-a) ds: the error is relative to the
// size of the history's contributions, whatever their signs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "fractional/caputo.hpp"

namespace fracdem::fractional {
namespace {

// an overlap-like history with turning points: a slow swing and a fast ripple
double history_value(double t) {
  const double pi = std::numbers::pi;
  return std::sin(2.0 * pi * t / 0.3) + 0.3 * std::sin(2.0 * pi * t / 0.0101 + 1.0) + 0.5 * t;
}

TEST(CaputoFast, AgreesWithDirectL1WithinItsBoundOverAMillionSteps) {
  constexpr std::int64_t kSteps = 1'000'000;
  const double dt = 1e-6, theta = 0.37;
  for (double a : {0.05, 0.5, 0.95}) {
    const Caputo fast(a, Scheme::Fast, FastOptions{.step = dt, .tolerance = 1e-9});
    const Caputo l1(a, Scheme::DirectL1);
    const double eps_k = fast.kernel()->max_relative_error();
    History hf, hl, hg;
    fast.begin(hf, 0.0);
    l1.begin(hl, 0.0);
    l1.begin(hg, 0.0);
    double t = 0.0, f_prev = history_value(0.0), g = 0.0;
    fast.begin(hf, f_prev);
    l1.begin(hl, f_prev);
    double worst_vs_bound = 0.0, worst_rel = 0.0;
    std::int64_t next_check = 10, checks = 0;
    for (std::int64_t m = 0; m < kSteps; ++m) {
      const double h = m == 0 ? theta * dt : dt;
      const double f = history_value(t + h);
      if (m + 1 == next_check || m + 1 == kSteps) {
        // the trial increments the integrators use (tabulated) and an arbitrary one (event location)
        for (double ht : {h, 0.5 * dt, 0.2137 * dt}) {
          const double ft = history_value(t + ht), gt = g + std::abs(ft - f_prev);
          const double df = fast.evaluate(hf, ht, ft), dl = l1.evaluate(hl, ht, ft), dg = l1.evaluate(hg, ht, gt);
          const double err = std::abs(df - dl);
          EXPECT_LE(err, (eps_k + 1e-13) * dg) << "a = " << a << " m = " << m << " trial " << ht / dt << " dt";
          worst_vs_bound = std::max(worst_vs_bound, err / dg);
          worst_rel = std::max(worst_rel, err / std::abs(dl));
        }
        next_check = static_cast<std::int64_t>(std::ceil(static_cast<double>(next_check) * 1.8));
        ++checks;
      }
      g += std::abs(f - f_prev);
      fast.commit(hf, h, f);
      l1.commit(hl, h, f);
      l1.commit(hg, h, g);
      f_prev = f;
      t += h;
    }
    EXPECT_TRUE(hf.compressed);
    EXPECT_GT(checks, 20);
    // bounded memory: the exponentials plus a window of one interval, however long the contact
    EXPECT_LE(Caputo::bytes(hf), sizeof(History) + sizeof(double) * (fast.kernel()->size() + 4));
    std::printf(
        "a = %.2f: %zu exponentials, kernel error %.2e; max |fast - L1| / L1[|f'|] = %.2e, "
        "max |fast - L1| / |L1| = %.2e; history %zu bytes (direct: %zu)\n",
        a, fast.kernel()->size(), eps_k, worst_vs_bound, worst_rel, Caputo::bytes(hf), Caputo::bytes(hl));
  }
}

// The switch point: the compressed form never loses against the direct sum after it.
TEST(CaputoFast, SwitchesOnceAndStaysCompressed) {
  const Caputo fast(0.3, Scheme::Fast, FastOptions{.step = 1e-3});
  History h;
  fast.begin(h, 0.0);
  for (int i = 1; i <= 5000; ++i) {
    fast.commit(h, 1e-3, std::sin(1e-3 * i));
    EXPECT_EQ(h.compressed, i > fast.switch_after());
    EXPECT_EQ(h.intervals(), i);
    if (h.compressed) {
      EXPECT_EQ(h.h.size(), 1u);  // the window: the newest interval only
    }
  }
}

}  // namespace
}  // namespace fracdem::fractional
