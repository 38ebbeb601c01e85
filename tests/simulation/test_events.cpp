// Contact events: the anti-chatter rule, the paper's Fig. 2 stack, conservation laws, clusters.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <random>

#include "contact/table.hpp"
#include "fracdem/simulation.hpp"
#include "support/lattice.hpp"

namespace fracdem {
namespace {

// A heavy particle resting exactly on a plate that vibrates by +-A: the overlap crosses zero
// twice per period. With eps > A the pair never separates by eps, so it is one contact for the
// whole run; with eps < A every period is a new contact.
int begins_on_vibrating_plate(double eps, double amplitude, int* ends) {
  Spec s;
  s.dimension = 1;
  s.step = 1e-5;
  s.event_tolerance = eps;
  s.contact.kind = laws::Kind::SpringDashpot;
  s.contact.stiffness = 1.0;  // soft and heavy: the particle stays put to 1e-15 m
  s.contact.damping = 0.0;
  s.walls.push_back({"plate", {0, 0, 0}, {1, 0, 0}, VibrationSpec{amplitude, 100.0, 0.0, std::nullopt}});
  s.particles.push_back({1e-3, 1e3, "heavy", {1e-3, 0, 0}, {0, 0, 0}, {}, std::nullopt});
  const Compiled c = compile(s);
  EXPECT_TRUE(c.ok()) << (c.problems.empty() ? "" : c.problems[0].what);
  State st = c.state;
  int begins = 0;
  *ends = 0;
  for (int n = 0; n < 10000; ++n) {  // 0.1 s: ten periods
    step(c.model, st);
    for (const auto& ev : st.events) (ev.type == ContactEvent::Type::Begin ? begins : *ends) += 1;
    st.events.clear();
  }
  return begins;
}

TEST(Events, NoChatterWhenTheGapStaysBelowEps) {
  int ends = 0;
  EXPECT_EQ(begins_on_vibrating_plate(1e-9, 2.5e-10, &ends), 1);
  EXPECT_EQ(ends, 0);
  // the same motion with eps below the amplitude: one contact per period
  EXPECT_EQ(begins_on_vibrating_plate(1e-11, 2.5e-10, &ends), 10);
  EXPECT_GE(ends, 9);
}

Spec fig2_stack(double alpha) {
  // docs/model.md, "The paper's Fig. 2": four particles falling onto the plate, gaps 4e-4 m, plate gap 0.029 m
  Spec s;
  s.dimension = 1;
  s.step = 2e-6;
  s.contact.kind = laws::Kind::Fractional;
  s.contact.alpha = alpha;
  s.contact.contact_time = 1e-4;
  s.contact.restitution = 0.9;
  s.walls.push_back({"plate", {0, 0, 0}, {1, 0, 0}, std::nullopt});
  const double r = 0.0014;
  double x = 0.029 + r;
  for (int i = 0; i < 4; ++i, x += 2 * r + 4e-4)
    s.particles.push_back({r, 1.35e-5, "grain", {x, 0, 0}, {-0.21, 0, 0}, {}, std::nullopt});
  return s;
}

TEST(Events, Fig2StackEventsAreConsistent) {
  for (double alpha : {0.1, 0.89}) {
    const Compiled c = compile(fig2_stack(alpha));
    ASSERT_TRUE(c.ok());
    State st = c.state;
    std::map<std::pair<std::int64_t, std::int64_t>, double> open;  // pair of ids -> begin time
    int begins = 0, ends = 0, plate_hits_0 = 0;
    double last_time = 0.0;
    while (st.time < 0.3) {
      step(c.model, st);
      for (const auto& ev : st.events) {
        const auto key = std::make_pair(ev.i, ev.j);
        EXPECT_GE(ev.time, last_time - 2e-6);  // logged within the step they happen in
        EXPECT_LE(ev.time, st.time);
        if (ev.type == ContactEvent::Type::Begin) {
          EXPECT_FALSE(open.count(key)) << "begin twice without an end";
          open[key] = ev.time;
          ++begins;
          plate_hits_0 += ev.i == 0 && ev.j < 0;
          if (ev.i == 0 && ev.j < 0) std::printf("  a = %.2f: particle 0 meets the plate at %.6f s\n", alpha, ev.time);
        } else {
          ASSERT_TRUE(open.count(key)) << "end without a begin";
          EXPECT_GT(ev.time, open[key]);
          EXPECT_GE(ev.max_overlap, 0.0);
          open.erase(key);
          ++ends;
        }
      }
      last_time = st.time;
      st.events.clear();
    }
    // every contact still open is in the table, and every contact in the table is open
    EXPECT_EQ(open.size(), st.contacts.size());
    const auto& ct = st.contacts;
    for (const auto k : ct.ordered())
      EXPECT_TRUE(open.count({st.particles.id[ct.i[k]], ct.j[k] < 0 ? ct.j[k] : st.particles.id[ct.j[k]]}));
    EXPECT_EQ(begins, st.contacts_begun);
    EXPECT_EQ(ends, st.contacts_ended);
    const auto d = diagnostics(c.model, st);
    std::printf(
        "a = %.2f: %d begins, %d ends, %zu open at 0.3 s; particle 0 hit the plate %d times; "
        "%lld clusters; kinetic %.3e J of %.3e J\n",
        alpha, begins, ends, open.size(), plate_hits_0, static_cast<long long>(d.clusters), d.kinetic,
        st.initial_kinetic);
    // the paper's account: at low a the first particle meets the plate more than once; at
    // a = 0.89 the four stay clustered on the plate
    if (alpha < 0.5) {
      EXPECT_GE(plate_hits_0, 2);
    } else {
      EXPECT_EQ(ends, 0);
      ASSERT_EQ(d.clusters, 1);
      EXPECT_EQ(clusters(c.model, st)[0].size(), 4u);
      EXPECT_GE(st.contacts.find(st.index_of(0), wall_partner(0)), 0);
    }
  }
}

// Pair forces are equal and opposite, event corrections included: momentum is conserved to
// round-off in a periodic box without walls or external forces.
TEST(Events, MomentumConservedToRoundOff) {
  for (auto integ : {IntegratorKind::Verlet, IntegratorKind::RK4}) {
    for (auto law : {laws::Kind::Fractional, laws::Kind::SpringDashpot}) {
      Spec s;
      s.dimension = 2;
      s.step = 1e-6;
      s.integrator = integ;
      s.contact.kind = law;
      if (law == laws::Kind::Fractional) s.contact.alpha = 0.3;
      s.contact.contact_time = 1e-4;
      s.contact.restitution = 0.8;
      s.domain = DomainSpec{{0, 0, 0}, {0.03, 0.03, 0}, {true, true, false}};
      std::mt19937_64 rng(5);
      std::uniform_real_distribution<double> u(-0.5, 0.5);
      for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j)
          s.particles.push_back({0.0014,
                                 1.35e-5 * (1.0 + 0.5 * (u(rng) + 0.5)),
                                 "grain",
                                 {0.0025 + 0.005 * i, 0.0025 + 0.005 * j, 0},
                                 {u(rng), u(rng), 0},
                                 {},
                                 std::nullopt});
      const Compiled c = compile(s);
      ASSERT_TRUE(c.ok()) << c.problems[0].what;
      State st = c.state;
      const Vec3 p0 = diagnostics(c.model, st).momentum;
      double scale = 0.0;
      for (std::size_t i = 0; i < st.particles.size(); ++i) scale += st.particles.mass[i] * norm(st.particles.v[i]);
      for (int n = 0; n < 20000; ++n) step(c.model, st);
      const Vec3 dp = diagnostics(c.model, st).momentum - p0;
      EXPECT_LT(norm(dp), 1e-13 * scale);
      EXPECT_GT(st.contacts_begun, 30);
    }
  }
}

// The energy balance error of the Fig. 2 stack falls as dt falls.
TEST(Events, EnergyBalanceConvergesWithTheStep) {
  for (double alpha : {0.1, 0.5}) {
    double previous = 0.0;
    for (int k = 0; k < 3; ++k) {
      Spec s = fig2_stack(alpha);
      s.step = 2e-6 / (1 << k);
      const Compiled c = compile(s);
      State st = c.state;
      double worst = 0.0;
      while (st.time < 0.16) {  // through the first collisions with the plate
        step(c.model, st);
        worst = std::max(worst, std::abs(diagnostics(c.model, st).energy_error));
      }
      const double rel = worst / st.initial_kinetic;
      std::printf("a = %.1f dt = %.2e: max |energy balance error| = %.3e of the initial kinetic energy\n", alpha,
                  s.step, rel);
      EXPECT_LT(rel, 1e-3);
      if (k > 0) {
        EXPECT_GT(previous / rel, 2.5) << "the error should fall like dt^(2-a)";
      }
      previous = rel;
    }
  }
}

TEST(Events, ClustersAreConnectedComponents) {
  Model m;
  State st;
  for (int i = 0; i < 6; ++i) st.particles.push_back({}, {}, 1.0, 1.0, 0, i);
  st.next_id = 6;
  st.reindex();
  for (auto [i, j] : {std::pair{0, 2}, {2, 4}, {1, 5}}) contact::Table(st.contacts).allocate(i, j, 0);
  contact::Table(st.contacts).allocate(3, wall_partner(0), 0);  // walls do not join groups
  const auto groups = clusters(m, st);
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_EQ(groups[0], (std::vector<std::int64_t>{0, 2, 4}));
  EXPECT_EQ(groups[1], (std::vector<std::int64_t>{1, 5}));
  EXPECT_EQ(diagnostics(m, st).clusters, 2);  // (counted without listing them)
}

// A State that leaves the begins out of its log (as the output files do) steps to the same bits,
// logs the same ends in the same order, and counts the same begins; the cluster count follows the
// clusters listed all along.
TEST(Events, BeginsLeftOutOfTheLogChangeNothingElse) {
  const Spec s = testing::lattice_gas(6, 1.0, 0.1, 21);
  const Compiled c = compile(s);
  ASSERT_TRUE(c.ok()) << c.problems[0].what;
  State all = c.state, ends = c.state;
  ends.log_begins = false;
  std::int64_t begins = 0, ended = 0;
  for (int k = 0; k < 3000; ++k) {
    step(c.model, all);
    step(c.model, ends);
    std::vector<ContactEvent> all_ends;
    for (const auto& e : all.events)
      if (e.type == ContactEvent::Type::Begin)
        ++begins;
      else
        all_ends.push_back(e);
    for (const auto& e : ends.events) ASSERT_EQ(e.type, ContactEvent::Type::End) << "step " << k;
    ASSERT_EQ(all_ends.size(), ends.events.size()) << "step " << k;
    for (std::size_t q = 0; q < all_ends.size(); ++q) {
      EXPECT_EQ(all_ends[q].i, ends.events[q].i);
      EXPECT_EQ(all_ends[q].j, ends.events[q].j);
      EXPECT_EQ(all_ends[q].time, ends.events[q].time);
    }
    ended += static_cast<std::int64_t>(all_ends.size());
    all.events.clear(), ends.events.clear();
    if (k % 500 == 0) {
      EXPECT_EQ(diagnostics(c.model, all).clusters, static_cast<std::int64_t>(clusters(c.model, all).size()));
    }
  }
  EXPECT_GT(begins, 300);  // the lattice's first step, and collisions after it
  EXPECT_GT(ended, 100);
  EXPECT_EQ(all.contacts_begun, begins);
  EXPECT_EQ(ends.contacts_begun, begins);
  const std::size_t np = all.particles.size();
  EXPECT_EQ(0, std::memcmp(all.particles.x.data(), ends.particles.x.data(), np * sizeof(Vec3)));
  EXPECT_EQ(0, std::memcmp(all.particles.v.data(), ends.particles.v.data(), np * sizeof(Vec3)));
}

// A grazing pass that touches only inside one step (apart at both ends of it): the contact is
// found on the step's path. A passes B at offset b just under R = r_A + r_B; on the straight path
// (no force acts at the step's start) it touches while |v t| < sqrt(R^2 - b^2) around the closest
// approach, and its force pushes B off the line by int k delta (b / |sep|) dt.
TEST(Events, AContactInsideOneStepIsFound) {
  constexpr double r = 1e-3, R = 2 * r, m = 1e-5, v = 1.0, dt = 1e-5;
  const double b = R * (1.0 - 1e-6), half = std::sqrt(R * R - b * b) / v;  // half the contact: 2.8e-6 s
  for (auto integ : {IntegratorKind::Verlet, IntegratorKind::RK4}) {
    Spec s;
    s.dimension = 2;
    s.step = dt;
    s.integrator = integ;
    s.contact.kind = laws::Kind::SpringDashpot;
    s.contact.contact_time = 2e-4, s.contact.restitution = 1.0;
    const double tc = 20.5 * dt;  // the closest approach, mid-step
    s.particles.push_back({r, m, "g", {0, 0, 0}, {v, 0, 0}, {}, std::nullopt});
    s.particles.push_back({r, m, "g", {v * tc, b, 0}, {0, 0, 0}, {}, std::nullopt});
    Compiled c = compile(s);
    ASSERT_TRUE(c.ok()) << c.problems[0].what;
    std::vector<ContactEvent> log;
    while (c.state.time < 40 * dt) {
      step(c.model, c.state);
      log.insert(log.end(), c.state.events.begin(), c.state.events.end());
      c.state.events.clear();
    }
    ASSERT_EQ(log.size(), 2u) << "one begin, one end";
    EXPECT_NEAR(log[0].time, tc - half, 1e-3 * half);
    EXPECT_NEAR(log[1].time, tc + half, 1e-3 * half);
    // the exact impulse on the straight path, by Simpson's rule
    const double k = *c.model.interactions[0].coefficients(0.5 * m).data();
    const int nq = 2000;
    double J = 0.0;
    for (int q = 0; q <= nq; ++q) {
      const double t = -half + 2 * half * q / nq, sep = std::sqrt(b * b + v * v * t * t);
      J += (q == 0 || q == nq ? 1.0 : (q % 2 ? 4.0 : 2.0)) * k * std::max(R - sep, 0.0) * b / sep;
    }
    J *= 2 * half / (3.0 * nq);
    const Vec3 vb = c.state.velocity(1), va = c.state.velocity(0);
    std::printf("%s: contact %.4e s to %.4e s inside step %lld, B pushed at %.6e m/s (exact %.6e)\n",
                integ == IntegratorKind::Verlet ? "verlet" : "rk4", log[0].time, log[1].time,
                static_cast<long long>(tc / dt), vb.y, J / m);
    EXPECT_NEAR(vb.y, J / m, 1e-3 * J / m);
    EXPECT_NEAR(va.y + vb.y, 0.0, 1e-15) << "momentum";
  }
}

}  // namespace
}  // namespace fracdem
