// The fast history's tolerance against the exact solutions: what a looser bound on its kernel
// does to the error of each exact-solution case of test_impact.cpp at dt = t_c / 100 (a particle on
// a wall and a head-on pair, both integrators, contacts that end and a cohesive one that lasts 20
// t_c), measured against the direct L1 sum on the same grid (the fast scheme with no kernel error).
// The default tolerance is the loosest whose effect on every case's error is below 1% of that
// error (docs/performance.md, "The Caputo history"); the table is printed for every tolerance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

#include "fractional/caputo.hpp"
#include "support/impact.hpp"

namespace fracdem {
namespace {

using testing::kMass, testing::kRadius, testing::kSpeed, testing::kTc;
using testing::stiffness, testing::damping;

// the errors a case's test checks: of the overlap (max over the contact, relative to its peak),
// and, for a contact that ends, of its duration and restitution
struct Errors {
  double overlap = 0, duration = 0, restitution = 0;
};

struct Case {
  double a;
  IntegratorKind integ;
  bool pair;
  double run_for;  // s
  bool ends;
};

Errors simulate(const Case& cs, fractional::Scheme scheme, double tolerance, double dt = kTc / 100) {
  LawSpec law;
  law.kind = laws::Kind::Fractional;
  law.alpha = cs.a;
  law.stiffness = stiffness();
  law.damping = damping();
  law.history = scheme;
  law.history_tolerance = tolerance;
  const Compiled c = compile(testing::binary_contact(law, dt, cs.pair, cs.integ, kRadius, kMass, kSpeed));
  EXPECT_TRUE(c.ok()) << (c.problems.empty() ? "" : c.problems[0].what);
  const double m_eff = cs.pair ? 0.5 * kMass : kMass;
  const double K = std::pow(damping(), cs.a) * std::pow(stiffness(), 1.0 - cs.a);
  const testing::ExactImpact exact{cs.a, K / m_eff, kSpeed};
  const auto duration = exact.duration(cs.run_for);
  const double t_star = 10.37 * dt;  // (binary_contact: the contact begins 0.37 dt into the 11th step)
  State st = c.state;
  double worst = 0, peak = 0, t_begin = 0, t_end = -1;
  while (st.time < t_star + cs.run_for) {
    step(c.model, st);
    for (const auto& ev : st.events) (ev.type == ContactEvent::Type::Begin ? t_begin : t_end) = ev.time;
    st.events.clear();
    const double tau = st.time - t_star;
    const double overlap = cs.pair ? 2 * kRadius - (st.position(1).x - st.position(0).x) : kRadius - st.position(0).x;
    if (tau > 0 && (!duration || tau < *duration)) {
      worst = std::max(worst, std::abs(overlap - exact.overlap(tau)));
      peak = std::max(peak, exact.overlap(tau));
    }
    if (t_end >= 0 && st.time > t_end + 3 * dt) break;
  }
  Errors e;
  e.overlap = worst / peak;
  if (cs.ends) {
    EXPECT_GE(t_end, 0.0) << "a = " << cs.a << ": the contact did not end";
    e.duration = std::abs((t_end - t_begin) - *duration) / *duration;
    const double v = cs.pair ? (st.velocity(1).x - st.velocity(0).x) : st.velocity(0).x;
    const double want = exact.restitution(*duration);
    e.restitution = std::abs(v / kSpeed - want) / want;
  }
  return e;
}

std::vector<Case> cases() {
  std::vector<Case> out;
  for (const auto integ : {IntegratorKind::Verlet, IntegratorKind::RK4})
    for (const bool pair : {false, true}) {
      for (const double a : {0.05, 0.25, 0.35}) {
        const double K = std::pow(damping(), a) * std::pow(stiffness(), 1.0 - a);
        const testing::ExactImpact exact{a, K / (pair ? 0.5 * kMass : kMass), kSpeed};
        out.push_back({a, integ, pair, 3 * *exact.duration(1.0), true});
      }
      out.push_back({0.6, integ, pair, 20 * kTc, false});  // cohesive: the contact lasts
    }
  return out;
}

// The largest effect, over a case's errors, of the fast history at `tolerance` against the
// direct sum: |err_fast - err_direct| / err_direct.
double effect(const Errors& fast, const Errors& direct, bool ends) {
  const auto rel = [](double f, double d) { return std::abs(f - d) / d; };
  double e = rel(fast.overlap, direct.overlap);
  if (ends) e = std::max({e, rel(fast.duration, direct.duration), rel(fast.restitution, direct.restitution)});
  return e;
}

TEST(HistoryTolerance, DefaultChangesNoExactSolutionErrorByOnePercent) {
  const std::vector<double> tolerances = {1e-9, 1e-8, 1e-7, 1e-6, 1e-5, 1e-4};
  std::printf(
      "effect of the fast history's tolerance on each exact-solution error (dt = t_c/100), "
      "|err_fast - err_direct| / err_direct:\n%-27s",
      "case");
  for (double t : tolerances) std::printf(" %8.0e", t);
  std::printf("\n");
  std::vector<double> worst(tolerances.size(), 0.0);
  for (const Case& cs : cases()) {
    const Errors direct = simulate(cs, fractional::Scheme::DirectL1, fractional::kDefaultHistoryTolerance);
    std::printf("%-6s %-4s a = %.2f %-8s", cs.integ == IntegratorKind::Verlet ? "verlet" : "rk4",
                cs.pair ? "pair" : "wall", cs.a, cs.ends ? "" : "(20 t_c)");
    for (std::size_t q = 0; q < tolerances.size(); ++q) {
      const double e = effect(simulate(cs, fractional::Scheme::Fast, tolerances[q]), direct, cs.ends);
      worst[q] = std::max(worst[q], e);
      std::printf(" %8.1e", e);
    }
    std::printf("\n");
    const double at_default =
        effect(simulate(cs, fractional::Scheme::Fast, fractional::kDefaultHistoryTolerance), direct, cs.ends);
    EXPECT_LT(at_default, 0.01) << "a = " << cs.a << (cs.pair ? " pair" : " wall");
  }
  std::printf("%-27s", "largest");
  for (double w : worst) std::printf(" %8.1e", w);
  std::printf("\n");
}

// Where the step is finer the discretisation error is smaller and the kernel's is not, so the
// default's effect grows: the bounds docs/performance.md states (measured 4.8e-2 and 1.7e-1).
TEST(HistoryTolerance, DefaultAtFinerSteps) {
  for (const auto& [div, bound] : {std::pair{200, 0.1}, std::pair{400, 0.3}}) {
    double worst = 0.0;
    for (const Case& cs : cases()) {
      const double dt = kTc / div;
      const Errors direct = simulate(cs, fractional::Scheme::DirectL1, fractional::kDefaultHistoryTolerance, dt);
      const Errors fast = simulate(cs, fractional::Scheme::Fast, fractional::kDefaultHistoryTolerance, dt);
      worst = std::max(worst, effect(fast, direct, cs.ends));
    }
    std::printf("dt = t_c/%d: the default tolerance's largest effect on an exact-solution error: %.1e\n", div, worst);
    EXPECT_LT(worst, bound) << "dt = t_c/" << div;
  }
}

}  // namespace
}  // namespace fracdem
