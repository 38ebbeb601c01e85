// Properties of the Caputo schemes that hold exactly (to round-off) on any grid.
#include "fractional/caputo.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "fractional/mittag_leffler.hpp"

namespace fracdem::fractional {
namespace {

constexpr Scheme kSchemes[] = {Scheme::DirectL1, Scheme::DirectLinear, Scheme::Fast};

// A random grid on [0, T]: a partial first interval, then steps of `step` jittered unless uniform.
std::vector<double> random_grid(std::mt19937_64& rng, double step, int n, bool jitter) {
  std::uniform_real_distribution<double> u(0.05, 1.0), j(0.5, 1.5);
  std::vector<double> h{u(rng) * step};
  for (int i = 1; i < n; ++i) h.push_back(jitter ? j(rng) * step : step);
  return h;
}

// D^a f at the end of the grid hs: commit all but the last interval, evaluate the last.
template <class F>
double derivative_at_end(const Caputo& op, const std::vector<double>& hs, F f) {
  History hist;
  op.begin(hist, f(0.0));
  double t = 0.0;
  for (std::size_t i = 0; i + 1 < hs.size(); ++i) {
    t += hs[i];
    op.commit(hist, hs[i], f(t));
  }
  return op.evaluate(hist, hs.back(), f(t + hs.back()));
}

double grid_end(const std::vector<double>& hs) {
  double t = 0.0;
  for (double h : hs) t += h;
  return t;
}

TEST(Caputo, ExactForLinearFunctionsOnAnyGrid) {
  std::mt19937_64 rng(1);
  for (Scheme s : kSchemes) {
    for (double a : {0.0, 0.3, 0.7, 1.0}) {
      for (bool jitter : {false, true}) {
        const double step = 1e-3;
        const auto hs = random_grid(rng, step, 300, jitter);
        const Caputo op(a, s, FastOptions{.step = 0.5 * step});
        const double t = grid_end(hs);
        const double want = 2.5 * std::pow(t, 1.0 - a) * rgamma(2.0 - a);
        // exact to round-off; the fast scheme to its kernel's relative bound
        const double tol = s == Scheme::Fast ? op.kernel()->max_relative_error() + 1e-13 : 1e-12;
        EXPECT_NEAR(derivative_at_end(op, hs, [](double x) { return 2.5 * x; }), want, tol * want)
            << to_string(s) << " a = " << a << " jitter = " << jitter;
      }
    }
  }
}

TEST(Caputo, LinearSchemeExactForQuadraticsOnAnyGrid) {
  std::mt19937_64 rng(2);
  for (double a : {0.0, 0.1, 0.5, 0.9, 1.0}) {
    for (bool jitter : {false, true}) {
      const auto hs = random_grid(rng, 1e-2, 150, jitter);
      const Caputo op(a, Scheme::DirectLinear);
      const double t = grid_end(hs);
      const double want = 2.0 * std::pow(t, 2.0 - a) * rgamma(3.0 - a) + 3.0 * std::pow(t, 1.0 - a) * rgamma(2.0 - a);
      EXPECT_NEAR(derivative_at_end(op, hs, [](double x) { return x * x + 3.0 * x - 1.0; }), want, 1e-12 * want)
          << "a = " << a << " jitter = " << jitter;
    }
  }
}

// a = 0 is f - f(t*) and a = 1 is the derivative, through the same code as 0 < a < 1, and the
// result is continuous as a approaches either end.
TEST(Caputo, EndpointsAreTheLimitsOfTheSameCode) {
  std::mt19937_64 rng(3);
  const auto hs = random_grid(rng, 1e-2, 200, true);
  const auto f = [](double x) { return std::sin(3.0 * x) + 0.2; };
  const double t = grid_end(hs), t_prev = t - hs.back();
  for (Scheme s : kSchemes) {
    const auto d = [&](double a) { return derivative_at_end(Caputo(a, s, FastOptions{.step = 2e-3}), hs, f); };
    EXPECT_NEAR(d(0.0), f(t) - f(0.0), 1e-14) << to_string(s);
    EXPECT_NEAR(d(1e-9), d(0.0), 1e-8) << to_string(s);
    EXPECT_NEAR(d(1.0 - 1e-9), d(1.0), 1e-7 * std::abs(d(1.0))) << to_string(s);
    // a = 1: L1 and fast give the newest difference quotient; the linear scheme adds half the
    // previous slope times h, the first-order extrapolation of f' to t
    const double q = (f(t) - f(t_prev)) / hs.back();
    if (s != Scheme::DirectLinear) {
      EXPECT_NEAR(d(1.0), q, 1e-12 * std::abs(q)) << to_string(s);
    }
    EXPECT_NEAR(d(1.0), 3.0 * std::cos(3.0 * t), 0.05) << to_string(s);
  }
}

TEST(Caputo, EvaluateDoesNotCommitAndBeginResets) {
  for (Scheme s : kSchemes) {
    const Caputo op(0.4, s, FastOptions{.step = 0.01});
    History a, b;
    op.begin(a, 0.0);
    for (int i = 1; i <= 80; ++i) {
      const double t = 0.01 * i;
      // trial evaluations in between (as Runge-Kutta stages and event location do)
      (void)op.evaluate(a, 0.005, std::sin(t - 0.005));
      (void)op.evaluate(a, 0.0031, 42.0);
      op.commit(a, 0.01, std::sin(t));
    }
    // a reused history, restarted, gives bit-identical results to a fresh one
    op.begin(a, 0.0);
    op.begin(b, 0.0);
    for (int i = 1; i <= 80; ++i) {
      const double t = 0.01 * i;
      EXPECT_EQ(op.evaluate(a, 0.01, std::sin(t)), op.evaluate(b, 0.01, std::sin(t))) << to_string(s);
      op.commit(a, 0.01, std::sin(t));
      op.commit(b, 0.01, std::sin(t));
    }
  }
}

// Before it compresses, the fast scheme is the paper's eq. 8 with weights tabulated once per law on the
// engine's grid (a partial first interval, then whole steps): direct L1 to round-off, for the
// integrators' increments (one step, half a step) and any other (event location), at every length.
TEST(Caputo, FastIsDirectL1BeforeItSwitches) {
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double dt = 1e-3;
  double worst = 0.0;
  for (double a : {0.0, 0.05, 0.3, 0.7, 0.95, 1.0}) {
    const Caputo fast(a, Scheme::Fast, FastOptions{.step = dt, .switch_after = 200}), l1(a, Scheme::DirectL1);
    for (double theta : {1.0, 0.37, 1e-6}) {
      History hf, hl, hg;  // hg: the same grid with |increments|, for the scale of the sum
      fast.begin(hf, 0.0), l1.begin(hl, 0.0), l1.begin(hg, 0.0);
      double f = 0.0, g = 0.0;
      for (std::int64_t m = 0; m < fast.switch_after(); ++m) {
        for (double trial : {dt, 0.5 * dt, 0.9137 * dt, 0.31 * dt, 1e-5 * dt}) {
          const double ft = f + u(rng) * trial, gt = g + std::abs(ft - f);
          const double df = fast.evaluate(hf, trial, ft), dl = l1.evaluate(hl, trial, ft),
                       dg = l1.evaluate(hg, trial, gt);
          EXPECT_LE(std::abs(df - dl), 2e-13 * dg)
              << "a = " << a << " theta = " << theta << " m = " << m << " trial " << trial / dt << " dt";
          if (dg > 0) worst = std::max(worst, std::abs(df - dl) / dg);
        }
        const double h = m == 0 ? theta * dt : dt, fn = f + u(rng) * h;
        fast.commit(hf, h, fn), l1.commit(hl, h, fn), l1.commit(hg, h, g + std::abs(fn - f));
        g += std::abs(fn - f), f = fn;
        EXPECT_FALSE(hf.compressed);
      }
      fast.commit(hf, dt, f);
      EXPECT_TRUE(hf.compressed);
    }
  }
  std::printf("fast scheme before compressing: max |D - D_L1| / L1[|df|] = %.1e\n", worst);
}

// Once compressed on the engine's grid, a fast history lives in an old slot: the same sums as the
// History it was packed from, to the bit, for every trial increment, over thousands of steps; an
// irregular interval is refused (the engine then goes back to the History).
TEST(Caputo, OldSlotsAreTheCompressedHistoryToTheBit) {
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double dt = 1e-3;
  for (double a : {0.0, 0.05, 0.5, 0.95, 1.0}) {
    const Caputo op(a, Scheme::Fast, FastOptions{.step = dt});
    History hist;
    op.begin(hist, 0.0);
    double f = 0.0;
    for (std::int64_t m = 0; m <= op.switch_after(); ++m) {
      EXPECT_FALSE(op.packable(hist));
      f += u(rng) * dt;
      op.commit(hist, m == 0 ? 0.41 * dt : dt, f);
    }
    ASSERT_TRUE(op.packable(hist)) << "a = " << a;
    std::vector<double> y(Caputo::kOldHead), v(op.old_states());  // (a head and its states)
    op.old_pack(hist, y.data(), v.data());
    for (int n = 0; n < 3000; ++n) {
      for (double trial : {dt, 0.5 * dt, 0.37 * dt, 1e-5 * dt}) {
        const double ft = f + u(rng) * trial;
        ASSERT_EQ(op.old_evaluate(y.data(), v.data(), trial, ft), op.evaluate(hist, trial, ft))
            << "a = " << a << " step " << n << " trial " << trial / dt << " dt";
      }
      f += u(rng) * dt;
      ASSERT_TRUE(op.old_commit(y.data(), v.data(), dt, f));
      op.commit(hist, dt, f);
    }
    const std::vector<double> before = y, before_v = v;
    EXPECT_FALSE(op.old_commit(y.data(), v.data(), 0.5 * dt, f));
    EXPECT_TRUE(y == before && v == before_v);
    History back;
    op.old_unpack(y.data(), v.data(), back);
    EXPECT_EQ(back.f0, hist.f0);
    EXPECT_EQ(back.h, hist.h);
    EXPECT_EQ(back.f, hist.f);
    EXPECT_EQ(back.merged, hist.merged);
    EXPECT_EQ(back.f_merged, hist.f_merged);
    EXPECT_EQ(back.soe, hist.soe);
    EXPECT_TRUE(back.compressed);
    op.commit(hist, 0.5 * dt, f);  // an irregular interval: a History from now on
    EXPECT_FALSE(op.packable(hist));
  }
}

// A first interval longer than the step is irregular: the young tables take at most one.
TEST(Caputo, AFirstIntervalLongerThanTheStepIsIrregular) {
  const double dt = 1e-3;
  const Caputo op(0.5, Scheme::Fast, FastOptions{.step = dt}), l1(0.5, Scheme::DirectL1);
  History hist, ref;
  op.begin(hist, 0.0), l1.begin(ref, 0.0);
  std::vector<double> y(op.young_stride());
  op.young_begin(y.data(), 0.0);
  EXPECT_FALSE(op.young_commit(y.data(), 1.5 * dt, 1e-3));
  EXPECT_TRUE(op.young_commit(y.data(), dt, 1e-3));
  op.commit(hist, 1.5 * dt, 1e-3), l1.commit(ref, 1.5 * dt, 1e-3);
  EXPECT_TRUE(hist.irregular);
  for (int m = 0; m < 40; ++m) {
    const double f = 1e-3 + 1e-4 * m;
    op.commit(hist, dt, f), l1.commit(ref, dt, f);
    for (double trial : {dt, 0.5 * dt, 0.3 * dt})
      ASSERT_NEAR(op.evaluate(hist, trial, f + 1e-4), l1.evaluate(ref, trial, f + 1e-4),
                  op.kernel()->max_relative_error() * std::abs(l1.evaluate(ref, trial, f + 1e-4)) + 1e-12)
          << "interval " << m;
  }
  EXPECT_FALSE(op.packable(hist));
}

TEST(Caputo, SchemeNamesRoundTrip) {
  for (Scheme s : kSchemes) EXPECT_EQ(parse_scheme(to_string(s)), s);
  EXPECT_FALSE(parse_scheme("direct").has_value());
}

TEST(Caputo, RejectsBadArguments) {
  EXPECT_THROW(Caputo(1.5, Scheme::DirectL1), std::invalid_argument);
  EXPECT_THROW(Caputo(-0.1, Scheme::DirectL1), std::invalid_argument);
  EXPECT_THROW(Caputo(0.5, Scheme::Fast), std::invalid_argument);  // the fast scheme needs a step
}

}  // namespace
}  // namespace fracdem::fractional
