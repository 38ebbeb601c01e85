// Gravity, body forces and moving walls, each against an exact answer.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "fracdem/simulation.hpp"
#include "fractional/mittag_leffler.hpp"

namespace fracdem {
namespace {

constexpr double kPi = std::numbers::pi;

Spec one_particle(double dt, Vec3 x, Vec3 v) {
  Spec s;
  s.dimension = 2;
  s.step = dt;
  s.contact.kind = laws::Kind::SpringDashpot;
  s.contact.contact_time = 1e-4;
  s.contact.restitution = 0.9;
  s.particles.push_back({1e-3, 1e-5, "grain", x, v, {}, std::nullopt});
  return s;
}

TEST(External, FreeFallIsExactForVerlet) {
  Spec s = one_particle(1e-5, {0, 1, 0}, {0.3, 2.0, 0});
  s.gravity = {0, -9.81, 0};
  const Compiled c = compile(s);
  ASSERT_TRUE(c.ok());
  State st = c.state;
  for (int n = 0; n < 10000; ++n) step(c.model, st);
  const double t = st.time;
  // exact but for the rounding of 10^4 steps
  EXPECT_NEAR(st.position(0).y, 1.0 + 2.0 * t - 0.5 * 9.81 * t * t, 1e-11);
  EXPECT_NEAR(st.position(0).x, 0.3 * t, 1e-12);
  EXPECT_NEAR(st.velocity(0).y, 2.0 - 9.81 * t, 1e-10);
  // the work of gravity is the potential energy lost
  const auto d = diagnostics(c.model, st);
  EXPECT_NEAR(d.external_work, -1e-5 * 9.81 * (st.position(0).y - 1.0), 1e-15);
  EXPECT_NEAR(d.energy_error, 0.0, 1e-15);
}

// F(t) = A sin(w t + phi): v(t) = v0 + A/(m w) (cos phi - cos(w t + phi)); second order in dt.
TEST(External, SinusoidalBodyForce) {
  const double A = 2e-5, f = 50.0, phi = 0.3, m = 1e-5, w = 2 * kPi * f;
  double errors[2];
  for (int k = 0; k < 2; ++k) {
    Spec s = one_particle(1e-4 / (1 << k), {0, 0, 0}, {0, 0, 0});
    s.body_forces.push_back({{0, 0, 0}, {A, 0, 0}, f, phi, {}});
    const Compiled c = compile(s);
    ASSERT_TRUE(c.ok());
    State st = c.state;
    while (st.time < 0.1 - 1e-12) step(c.model, st);
    const double t = st.time;
    const double v = A / (m * w) * (std::cos(phi) - std::cos(w * t + phi));
    const double x = A / (m * w) * (std::cos(phi) * t - (std::sin(w * t + phi) - std::sin(phi)) / w);
    errors[k] = std::abs(st.position(0).x - x) / std::abs(x);
    EXPECT_NEAR(st.velocity(0).x, v, 1e-3 * A / (m * w));
    EXPECT_NEAR(diagnostics(c.model, st).energy_error, 0.0, 1e-6 * 0.5 * m * v * v + 1e-18);
  }
  EXPECT_NEAR(std::log2(errors[0] / errors[1]), 2.0, 0.1);
}

// Creep (docs/model.md, "The exact solution"): a particle set on the plate under gravity, fractional law. With
// delta(0) = delta'(0) = 0 and the load m g, m delta'' = m g - K D^a delta has the exact solution
//   delta(t) = g t^2 E_{2-a,3}(-lambda t^(2-a)) -> m g t^a / (K Gamma(1+a)),
// no static equilibrium: the overlap keeps growing.
TEST(External, CreepUnderConstantLoadFollowsTheExactSolution) {
  for (double a : {0.3, 0.6}) {
    Spec s;
    s.dimension = 1;
    s.step = 1e-6;
    s.gravity = {-9.81, 0, 0};
    s.contact.kind = laws::Kind::Fractional;
    s.contact.alpha = a;
    s.contact.contact_time = 1e-4;
    s.contact.restitution = 0.9;
    s.walls.push_back({"plate", {0, 0, 0}, {1, 0, 0}, std::nullopt});
    const double r = 1.4e-3, m = 1.35e-5;
    s.particles.push_back({r, m, "grain", {r, 0, 0}, {0, 0, 0}, {}, std::nullopt});  // touching, at rest
    const Compiled c = compile(s);
    ASSERT_TRUE(c.ok()) << c.problems[0].what;
    State st = c.state;
    double worst = 0, peak = 0, lambda = 0;
    while (st.time < 0.02) {
      step(c.model, st);
      if (st.contacts.size() == 1) lambda = st.contacts.coefficients(st.contacts.ordered()[0])[0] / m;
      const double t = st.time;
      const double exact = 9.81 * t * t * fractional::mittag_leffler(2.0 - a, 3.0, -lambda * std::pow(t, 2.0 - a));
      worst = std::max(worst, std::abs((r - st.position(0).x) - exact));
      peak = std::max(peak, exact);
    }
    const double t = st.time;
    const double creep = m * 9.81 * std::pow(t, a) / (lambda * m * std::tgamma(1.0 + a));
    std::printf("a = %.1f: overlap error %.2e of its largest value; at t = %.3f s overlap %.4e m, creep law %.4e m\n",
                a, worst / peak, t, r - st.position(0).x, creep);
    EXPECT_LT(worst / peak, 1e-3);
    EXPECT_EQ(st.contacts_ended, 0);
  }
}

// A plate vibrating under a bouncing particle feeds it energy; the balance closes only if the
// wall's work is counted, and closes better as dt falls.
TEST(External, VibratingPlateWorkClosesTheBalance) {
  double previous = 1.0;
  for (int k = 0; k < 3; ++k) {
    Spec s;
    s.dimension = 1;
    s.step = 2e-6 / (1 << k);
    s.gravity = {-9.81, 0, 0};
    s.contact.kind = laws::Kind::SpringDashpot;
    s.contact.contact_time = 1e-4;
    s.contact.restitution = 0.9;
    s.walls.push_back({"plate", {0, 0, 0}, {1, 0, 0}, VibrationSpec{2e-4, 60.0, 0.0, std::nullopt}});
    s.particles.push_back({1e-3, 1e-5, "grain", {1.5e-3, 0, 0}, {0, 0, 0}, {}, std::nullopt});
    const Compiled c = compile(s);
    ASSERT_TRUE(c.ok()) << c.problems[0].what;
    State st = c.state;
    double worst = 0.0, scale = 0.0;
    while (st.time < 0.2) {
      step(c.model, st);
      const auto d = diagnostics(c.model, st);
      worst = std::max(worst, std::abs(d.energy_error));
      scale = std::max(scale, d.kinetic);
    }
    EXPECT_GT(st.contacts_begun, 3);
    // the plate did real work: what is left of the external work after gravity's
    const double wall_work = diagnostics(c.model, st).external_work - 1e-5 * -9.81 * (st.position(0).x - 1.5e-3);
    EXPECT_GT(std::abs(wall_work), 0.1 * scale);
    const double rel = worst / scale;
    std::printf("dt = %.1e: %lld impacts, max |energy error| %.2e of the peak kinetic energy\n", s.step,
                static_cast<long long>(st.contacts_begun), rel);
    EXPECT_LT(rel, 1e-2);
    if (k > 0) {
      EXPECT_LT(rel, 0.5 * previous);
    }
    previous = rel;
  }
}

// A column of five particles at rest on a floor under gravity, in a bounded 1-D domain: each
// contact carries the weight above it (statics), so the packing's mean stress is
// sum_k W_k l_k / L, W_k the weight above contact k and l_k its branch length.
TEST(External, MeanStressOfAColumnAtRestIsItsStatics) {
  constexpr int n = 5;
  constexpr double r = 1e-3, m = 1e-5, g = 9.81, L = 0.05;
  Spec s;
  s.dimension = 1;
  s.step = 2e-6;
  s.gravity = {-g, 0, 0};
  s.contact.kind = laws::Kind::SpringDashpot;
  s.contact.contact_time = 1e-4, s.contact.restitution = 0.2;
  s.domain = DomainSpec{{0, 0, 0}, {L, 0, 0}, {false, false, false}};
  s.walls.push_back({"floor", {0, 0, 0}, {1, 0, 0}, std::nullopt});
  for (int k = 0; k < n; ++k) s.particles.push_back({r, m, "g", {r + k * 2.0001 * r, 0, 0}, {}, {}, std::nullopt});
  Compiled c = compile(s);
  ASSERT_TRUE(c.ok()) << c.problems[0].what;
  while (c.state.time < 0.2) step(c.model, c.state);
  const Diagnostics d = diagnostics(c.model, c.state);
  double want = 0.0;
  for (int k = 0; k + 1 < n; ++k) {
    const double l = c.state.position(k + 1).x - c.state.position(k).x;
    want += (n - 1 - k) * m * g * l / L;
  }
  std::printf("column at rest: sxx %.9e, statics %.9e\n", d.stress[0], want);
  EXPECT_NEAR(d.stress[0], want, 1e-6 * want);
  for (int q = 1; q < 6; ++q) EXPECT_EQ(d.stress[q], 0.0);
}

}  // namespace
}  // namespace fracdem
