// The processes' loads and the bisection's bricks: a tree of cuts gives every position one owner
// inside its brick (through periodic wraps), and a particle's load grows with the memory of the
// contacts it is in (a direct history: two doubles a step).
#include "domain/balance.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fracdem/simulation.hpp"
#include "scenario/scenario.hpp"

namespace fracdem::domain {
namespace {

TEST(Balance, ATreeOfCutsGivesEveryPositionOneOwnerInsideItsBrick) {
  // x cut at 0.3 (rank 0 below); above it y cut at 0.5 (ranks 1, 2); x periodic over [0, 1)
  const double inf = INFINITY;
  Bricks b;
  b.periodic = {true, false, false};
  b.lower = {0.0, -1.0, 0.0}, b.upper = {1.0, 1.0, 0.0};
  b.tree = {{0, 0.3, 1, 2}, {-1, 0.0, 0, 0}, {1, 0.5, 3, 4}, {-1, 0.0, 1, 0}, {-1, 0.0, 2, 0}};
  b.lo = {{0.0, -inf, -inf}, {0.3, -inf, -inf}, {0.3, 0.5, -inf}};
  b.hi = {{0.3, inf, inf}, {1.0, 0.5, inf}, {1.0, inf, inf}};
  ASSERT_EQ(b.size(), 3);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  int seen[3] = {0, 0, 0};
  for (int t = 0; t < 2000; ++t) {
    const Vec3 x{u(rng), u(rng), 0.0};
    const int r = b.rank_of(x);
    ASSERT_GE(r, 0);
    ASSERT_LT(r, 3);
    ++seen[r];
    const Vec3 y = b.wrap(x);
    EXPECT_GE(y.x, 0.0);
    EXPECT_LT(y.x, 1.0);
    for (int a = 0; a < 3; ++a) {
      EXPECT_GE(y[a], b.from(r, a)) << "rank " << r << " axis " << a;
      EXPECT_LT(y[a], b.to(r, a) + (a == 2 ? 1.0 : 0.0)) << "rank " << r << " axis " << a;
    }
  }
  for (int r = 0; r < 3; ++r) EXPECT_GT(seen[r], 100);
}

TEST(Balance, AParticlesLoadGrowsWithItsContactsMemory) {
  // two spheres pressed together by body forces (their contact lasts), a third far away
  const std::string text = R"(name: pressed
dimension: 2
time: {end: 0.01, step: 1.0e-6}
contact: {law: fractional, alpha: 0.5, contact_time: 1.0e-4, restitution: 0.9, history: direct-l1}
particles:
  - {position: [0.0, 0.0], radius: 0.001, mass: 1.0e-5}
  - {position: [0.002, 0.0], radius: 0.001, mass: 1.0e-5}
  - {position: [0.02, 0.0], radius: 0.001, mass: 1.0e-5}
body_forces:
  - {constant: [2.0e-4, 0.0], particles: [0]}
  - {constant: [-2.0e-4, 0.0], particles: [1]}
)";
  Compiled c = compile(io::parse_scenario(text, "pressed.yaml").spec);
  ASSERT_TRUE(c.ok());
  State st = c.state;
  for (int n = 0; n < 100; ++n) step(c.model, st);
  const std::vector<std::int64_t> at100 = loads(c.model, st);
  for (int n = 0; n < 100; ++n) step(c.model, st);
  const std::vector<std::int64_t> at200 = loads(c.model, st);
  ASSERT_EQ(at200.size(), 3u);
  ASSERT_EQ(st.contacts.size(), 1u);
  for (const std::int32_t id : {0, 1}) {
    const auto i = static_cast<std::size_t>(st.index_of(id));
    EXPECT_GT(at100[i], 64 + 16);
    EXPECT_EQ(at200[i] - at100[i], 2 * 100) << "particle " << id << ": a direct history keeps h and f per step";
  }
  EXPECT_EQ(at200[static_cast<std::size_t>(st.index_of(2))], 64);
  const comm::Comm alone;
  EXPECT_EQ(imbalance(alone, at200), 1.0);
}

}  // namespace
}  // namespace fracdem::domain
