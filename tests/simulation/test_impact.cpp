// Acceptance: a particle hitting a wall, and two particles head-on, under the fractional law,
// against the exact Mittag-Leffler solution (docs/model.md, "The exact solution"), for both integrators and the
// fast and direct histories; the contact begins inside a step. dt = t_c / 100 with t_c = 1e-4 s,
// the contact time from which k and c follow (the paper's Fig. 2 parameters).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "fractional/calibrate.hpp"
#include "fractional/caputo.hpp"
#include "laws/list.hpp"
#include "support/impact.hpp"

namespace fracdem {
namespace {

using testing::kMass, testing::kRadius, testing::kSpeed, testing::kTc;
using testing::stiffness, testing::damping;

struct Outcome {
  double t_begin = 0, t_end = 0;  // located events
  bool ended = false;
  double restitution = 0;    // separation speed after / approach speed
  double overlap_error = 0;  // max |delta - exact| / max exact, while in contact
  double energy_error = 0;   // max |energy balance error| / initial kinetic energy
};

// `pair`: two equal particles approaching at v0/2 each (m_eff = m/2) instead of one on a wall.
Outcome simulate(double a, IntegratorKind integ, fractional::Scheme scheme, double dt, bool pair, double run_for) {
  LawSpec law;
  law.kind = laws::Kind::Fractional;
  law.alpha = a;
  law.stiffness = stiffness();
  law.damping = damping();
  law.history = scheme;
  const Compiled c = compile(testing::binary_contact(law, dt, pair, integ, kRadius, kMass, kSpeed));
  const double gap = kSpeed * dt * 10.37;  // the contact begins 0.37 dt into a step
  EXPECT_TRUE(c.ok()) << (c.problems.empty() ? "" : c.problems[0].what);
  const double m_eff = pair ? 0.5 * kMass : kMass;
  const double K = std::pow(damping(), a) * std::pow(stiffness(), 1.0 - a);
  const testing::ExactImpact exact{a, K / m_eff, kSpeed};
  const auto duration = exact.duration(run_for);
  const double t_star = gap / kSpeed;
  State st = c.state;
  Outcome out;
  double worst = 0, peak = 0;
  while (st.time < t_star + run_for) {
    step(c.model, st);
    for (const auto& ev : st.events) (ev.type == ContactEvent::Type::Begin ? out.t_begin : out.t_end) = ev.time;
    for (const auto& ev : st.events) out.ended |= ev.type == ContactEvent::Type::End;
    st.events.clear();
    const double tau = st.time - t_star;
    const double overlap = pair ? 2 * kRadius - (st.position(1).x - st.position(0).x) : kRadius - st.position(0).x;
    if (tau > 0 && (!duration || tau < *duration)) {
      worst = std::max(worst, std::abs(overlap - exact.overlap(tau)));
      peak = std::max(peak, exact.overlap(tau));
    }
    out.energy_error = std::max(out.energy_error, std::abs(diagnostics(c.model, st).energy_error) / st.initial_kinetic);
    if (out.ended && st.time > out.t_end + 3 * dt) break;
  }
  out.overlap_error = worst / peak;
  out.restitution = pair ? (st.velocity(1).x - st.velocity(0).x) / kSpeed : st.velocity(0).x / kSpeed;
  return out;
}

double order(double e1, double e2) { return std::log(e1 / e2) / std::log(2.0); }

struct Case {
  IntegratorKind integ;
  fractional::Scheme scheme;
  bool pair;
};

void check_binary(const Case& cs) {
  for (double a : {0.0, 0.05, 0.1, 0.25, 0.35}) {
    const double K = std::pow(damping(), a) * std::pow(stiffness(), 1.0 - a);
    const testing::ExactImpact exact{a, K / (cs.pair ? 0.5 * kMass : kMass), kSpeed};
    const double duration = *exact.duration(1.0), e = exact.restitution(duration);
    Outcome o[3];
    for (int k = 0; k < 3; ++k) o[k] = simulate(a, cs.integ, cs.scheme, kTc / (100 << k), cs.pair, 3 * duration);
    const char* name = cs.integ == IntegratorKind::Verlet ? "verlet" : "rk4";
    for (int k = 0; k < 3; ++k) {
      ASSERT_TRUE(o[k].ended) << name << " a = " << a;
      const double dur_err = std::abs((o[k].t_end - o[k].t_begin) - duration) / duration;
      const double e_err = std::abs(o[k].restitution - e) / e;
      if (k == 0) {
        std::printf(
            "%-6s %-13s %-5s a = %.2f: duration %.4e (rel err %.1e), restitution %.5f (rel err %.1e), "
            "overlap err %.1e; orders %.2f %.2f\n",
            name, std::string(fractional::to_string(cs.scheme)).c_str(), cs.pair ? "pair" : "wall", a,
            o[0].t_end - o[0].t_begin, dur_err, o[0].restitution, e_err, o[0].overlap_error,
            order(o[0].overlap_error, o[1].overlap_error), order(o[1].overlap_error, o[2].overlap_error));
        EXPECT_LT(dur_err, 1e-3) << name << " a = " << a;
        EXPECT_LT(e_err, 1e-3) << name << " a = " << a;
        EXPECT_LT(o[k].overlap_error, 1e-3) << name << " a = " << a;
      }
      EXPECT_NEAR(o[k].t_begin, kSpeed * (kTc / (100 << k)) * 10.37 / kSpeed, 1e-9 * kTc) << "located begin";
    }
    // the error falls at the expected order: 2 - a (Verlet; RK4 with the L1 history), 4 for RK4 at a = 0
    const double want = a == 0.0 && cs.integ == IntegratorKind::RK4 ? 4.0 : 2.0 - a;
    EXPECT_NEAR(order(o[1].overlap_error, o[2].overlap_error), want, 0.2) << name << " a = " << a;
    EXPECT_NEAR(order(o[0].overlap_error, o[1].overlap_error), want, 0.25) << name << " a = " << a;
    // the energy balance closes to the integrator's accuracy, and better as dt falls
    EXPECT_LT(o[0].energy_error, 1e-3);
    EXPECT_LT(o[2].energy_error, o[0].energy_error);
  }
}

TEST(Impact, WallVerletFast) { check_binary({IntegratorKind::Verlet, fractional::Scheme::Fast, false}); }
TEST(Impact, WallVerletDirect) { check_binary({IntegratorKind::Verlet, fractional::Scheme::DirectL1, false}); }
TEST(Impact, WallRk4Fast) { check_binary({IntegratorKind::RK4, fractional::Scheme::Fast, false}); }
TEST(Impact, WallRk4Direct) { check_binary({IntegratorKind::RK4, fractional::Scheme::DirectL1, false}); }
TEST(Impact, PairVerletFast) { check_binary({IntegratorKind::Verlet, fractional::Scheme::Fast, true}); }
TEST(Impact, PairRk4Fast) { check_binary({IntegratorKind::RK4, fractional::Scheme::Fast, true}); }

// a = 0.6: the overlap never returns to zero (permanent cohesion) and follows the exact solution.
TEST(Impact, PermanentCohesionAtAlpha06) {
  for (auto integ : {IntegratorKind::Verlet, IntegratorKind::RK4}) {
    for (bool pair : {false, true}) {
      const Outcome o = simulate(0.6, integ, fractional::Scheme::Fast, kTc / 100, pair, 20 * kTc);
      EXPECT_FALSE(o.ended);
      EXPECT_LT(o.overlap_error, 1e-3) << (pair ? "pair" : "wall");
      std::printf("a = 0.60 %s %s: no end in 20 t_c, overlap err %.1e\n",
                  integ == IntegratorKind::Verlet ? "verlet" : "rk4", pair ? "pair" : "wall", o.overlap_error);
    }
  }
}

// No tension (docs/model.md, "The exact solution"): the contact also ends where P reaches zero. On a wall,
// P = -m delta'', and delta'' = -v0 lambda t^(a'-1) E_{a',a'}(-lambda t^a') (a' = 2 - a), so the
// force vanishes at the first zero t_p of E_{a',a'}; the particle then leaves at -delta'(t_p).
TEST(Impact, NoTensionEndsWhereTheForceVanishes) {
  for (double a : {0.1, 0.3, 0.6}) {
    const double K = std::pow(damping(), a) * std::pow(stiffness(), 1.0 - a), lambda = K / kMass, al = 2.0 - a;
    const auto e_aa = [&](double t) { return fractional::mittag_leffler(al, al, -lambda * std::pow(t, al)); };
    double lo = 1e-7, hi = lo;
    while (e_aa(hi) > 0.0) hi *= 1.1;
    for (int i = 0; i < 200; ++i) (e_aa(0.5 * (lo + hi)) > 0.0 ? lo : hi) = 0.5 * (lo + hi);
    const double tp = 0.5 * (lo + hi);
    const double e = -fractional::mittag_leffler(al, 1.0, -lambda * std::pow(tp, al));
    for (auto integ : {IntegratorKind::Verlet, IntegratorKind::RK4}) {
      const double dt = kTc / 100;
      LawSpec law;
      law.kind = laws::Kind::Fractional;
      law.alpha = a;
      law.stiffness = stiffness();
      law.damping = damping();
      law.no_tension = true;
      const Compiled c = compile(testing::binary_contact(law, dt, false, integ, kRadius, kMass, kSpeed));
      ASSERT_TRUE(c.ok());
      State st = c.state;
      double t_begin = 0, t_end = -1, min_force = 0;
      while (t_end < 0 && st.time < 0.01) {
        step(c.model, st);
        for (const auto& ev : st.events) (ev.type == ContactEvent::Type::Begin ? t_begin : t_end) = ev.time;
        st.events.clear();
        for (const auto k : st.contacts.ordered()) min_force = std::min(min_force, st.contacts.force(k));
      }
      ASSERT_GE(t_end, 0.0) << "a = " << a << ": the contact never ended";
      EXPECT_EQ(min_force, 0.0) << "no tension means no attraction";
      EXPECT_NEAR((t_end - t_begin) / tp, 1.0, 1e-3) << "a = " << a;
      EXPECT_NEAR(st.velocity(0).x / kSpeed / e, 1.0, 1e-3) << "a = " << a;
      std::printf("no tension, a = %.1f %s: force vanishes after %.4e s (exact %.4e), restitution %.5f (exact %.5f)\n",
                  a, integ == IntegratorKind::Verlet ? "verlet" : "rk4", t_end - t_begin, tp, st.velocity(0).x / kSpeed,
                  e);
    }
  }
}

// A particle dropped onto a plate under gravity with the no-tension rule bounces, is released
// while it still overlaps (P reached zero), and must act again when it presses the plate again:
// it comes to rest on the plate, carried by P = m g (at the spring-dashpot's overlap m g / k; the
// fractional contact creeps), instead of sinking through it.
TEST(Impact, NoTensionContactActsAgainWhenThePairPresses) {
  for (auto integ : {IntegratorKind::Verlet, IntegratorKind::RK4})
    for (double a : {-1.0, 0.3}) {  // -1: spring-dashpot
      LawSpec law;
      if (a < 0.0) {
        law.kind = laws::Kind::SpringDashpot;
      } else {
        law.kind = laws::Kind::Fractional;
        law.alpha = a;
      }
      law.contact_time = kTc, law.restitution = 0.5, law.no_tension = true;
      Spec s = testing::binary_contact(law, kTc / 50, false, integ, kRadius, kMass, kSpeed);
      s.gravity = {-9.81, 0, 0};
      Compiled c = compile(s);
      ASSERT_TRUE(c.ok());
      std::int64_t releases = 0;
      while (c.state.time < 0.1) {
        ASSERT_NO_THROW(step(c.model, c.state)) << "t = " << c.state.time;
        for (const auto& e : c.state.events) releases += e.type == ContactEvent::Type::End;
        c.state.events.clear();
      }
      const Contacts& ct = c.state.contacts;
      ASSERT_EQ(ct.size(), 1u);
      const std::size_t k = static_cast<std::size_t>(ct.ordered()[0]);
      const double weight = kMass * 9.81, P = ct.force(k);
      std::printf("%s %s: at rest after %lld ends, P / (m g) = %.6f, overlap %.3e m\n",
                  integ == IntegratorKind::Verlet ? "verlet" : "rk4", a < 0.0 ? "spring-dashpot" : "fractional 0.3",
                  static_cast<long long>(releases), P / weight, ct.overlap(k));
      EXPECT_TRUE(ct.touching(k));
      EXPECT_NEAR(P, weight, 1e-3 * weight);
      EXPECT_LT(std::abs(c.state.particles.v[0].x), 1e-4);
      if (a < 0.0) {
        const double k_spring = kMass * (M_PI * M_PI + std::log(0.5) * std::log(0.5)) / (kTc * kTc);
        EXPECT_NEAR(ct.overlap(k), weight / k_spring, 1e-3 * weight / k_spring);
      }
    }
}

}  // namespace
}  // namespace fracdem

namespace fracdem {
namespace {
using namespace fractional;

// A binary contact under `law` (wall, or a head-on pair), run to its end: located duration and
// the restitution from the velocities after it.
std::pair<double, double> measured(const LawSpec& law, bool pair, double dt) {
  const Compiled c = compile(testing::binary_contact(law, dt, pair, IntegratorKind::Verlet, kRadius, kMass, kSpeed));
  EXPECT_TRUE(c.ok()) << (c.problems.empty() ? "" : c.problems[0].what);
  State st = c.state;
  double t0 = 0, t1 = 0;
  bool ended = false;
  while (!ended && st.time < 1.0) {
    step(c.model, st);
    for (const auto& ev : st.events) (ev.type == ContactEvent::Type::Begin ? t0 : t1) = ev.time;
    for (const auto& ev : st.events) ended |= ev.type == ContactEvent::Type::End;
    st.events.clear();
  }
  EXPECT_TRUE(ended);
  const double e = pair ? (st.velocity(1).x - st.velocity(0).x) / kSpeed : st.velocity(0).x / kSpeed;
  return {t1 - t0, e};
}

// Fractional with contact_time and restitution but no alpha: a and K are calibrated per
// interaction, so the contact has exactly the restitution and duration asked for (the golden
// values are the request itself); with alpha given, the paper's convention stands, and the
// contact has what binary_contact (fracdem check's numbers) predicts from the exact solution.
TEST(Impact, CalibratedFractionalContactHasTheAskedRestitutionAndTime) {
  for (const bool pair : {false, true})
    for (const auto& [e, tc] : {std::pair{0.9, 1e-4}, {0.5, 1e-4}, {0.2, 2e-4}}) {
      LawSpec law;
      law.kind = laws::Kind::Fractional;
      law.contact_time = tc, law.restitution = e;
      law.history = fractional::Scheme::Fast;
      const auto [duration, restitution] = measured(law, pair, tc / 400);
      std::printf("calibrated %s: asked e = %.2f, t_c = %.0e s; got e = %.5f, t_c = %.5e s\n", pair ? "pair" : "wall",
                  e, tc, restitution, duration);
      EXPECT_NEAR(restitution, e, 1e-3 * e);
      EXPECT_NEAR(duration, tc, 1e-3 * tc);
    }
  // the paper's convention: alpha 0.3 with (t_c, e) = (1e-4, 0.5) rebounds at e(0.3) = 0.36
  LawSpec law;
  law.kind = laws::Kind::Fractional;
  law.alpha = 0.3, law.contact_time = 1e-4, law.restitution = 0.5;
  law.history = fractional::Scheme::Fast;
  const Compiled c = compile(testing::binary_contact(law, 1e-6, false, IntegratorKind::Verlet, kRadius, kMass, kSpeed));
  const auto want = laws::binary_contact(c.model.interactions[c.model.wall_law[0]], kMass, kSpeed);
  ASSERT_TRUE(want && want->contact_time);
  EXPECT_NEAR(want->restitution, fractional_restitution(0.3), 1e-12);
  const auto [duration, restitution] = measured(law, false, 2.5e-7);
  std::printf("alpha 0.3 with e = 0.5, t_c = 1e-4 s given: predicted e = %.5f, t_c = %.5e s; got %.5f, %.5e s\n",
              want->restitution, *want->contact_time, restitution, duration);
  EXPECT_NEAR(restitution, want->restitution, 1e-3 * want->restitution);
  EXPECT_NEAR(duration, *want->contact_time, 1e-3 * *want->contact_time);
  EXPECT_LT(restitution, 0.4);  // not what was given: the convention says so
}

}  // namespace
}  // namespace fracdem
