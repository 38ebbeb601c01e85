// A step is a transaction: one that throws UnstableError leaves the State as it was at its start
// (the same checkpoint bytes), whether it fails on an overlap beyond the bound or on a non-finite
// value, and with contacts beginning and ending in it.
#include <gtest/gtest.h>

#include "checkpoint/checkpoint.hpp"
#include "fracdem/simulation.hpp"
#include "support/lattice.hpp"
#include "support/list_counts.hpp"

namespace fracdem {
namespace {

// A dense periodic gas of 216 spheres far too fast for its soft law: overlaps pass half a radius
// within the first collisions, while new contacts begin in every step.
Spec runaway(laws::Kind law, IntegratorKind integ) {
  Spec s = testing::lattice_gas(6, 1.0, 30.0, 3, law);
  s.integrator = integ;
  if (law == laws::Kind::Fractional) s.contact.alpha = 0.2;
  return s;
}

TEST(Step, AFailedStepLeavesTheStateAsItWas) {
  for (auto law : {laws::Kind::SpringDashpot, laws::Kind::Fractional}) {
    for (auto integ : {IntegratorKind::Verlet, IntegratorKind::RK4}) {
      const Compiled c = compile(runaway(law, integ));
      ASSERT_TRUE(c.ok()) << c.problems[0].what;
      State st = c.state;
      bool failed = false;
      std::int64_t begun_before = 0;
      for (int n = 0; n < 2000 && !failed; ++n) {
        const std::string before = io::encode_checkpoint(c.model, {st, {}, 0.0});
        begun_before = st.contacts_begun;
        try {
          step(c.model, st);
        } catch (const UnstableError& e) {
          failed = true;
          EXPECT_NE(std::string(e.what()).find("overlaps by"), std::string::npos) << e.what();
          EXPECT_TRUE(io::encode_checkpoint(c.model, {st, {}, 0.0}) == before) << "the failed step changed the State";
          // and the State goes on from there as if the step had never been tried: the same failure
          State again = st;
          EXPECT_THROW(step(c.model, again), UnstableError);
          EXPECT_TRUE(io::encode_checkpoint(c.model, {again, {}, 0.0}) == before);
        }
        st.events.clear();
      }
      EXPECT_TRUE(failed) << "the run never became unstable";
      EXPECT_GT(begun_before, 100);  // contacts were beginning all along
    }
  }
}

// a step that fails once it has made new contacts takes them back, from the contact table and
// from the neighbour list's slots and rows' counts (support/list_counts.hpp): two pairs begin in
// the step, one of them overlapping by more than half a radius at its end
TEST(Step, AFailedStepTakesItsNewContactsBack) {
  for (auto integ : {IntegratorKind::Verlet, IntegratorKind::RK4}) {
    Spec s;
    s.dimension = 3;
    s.step = 1e-5;
    s.integrator = integ;
    s.contact.kind = laws::Kind::SpringDashpot;
    s.contact.contact_time = 1e-3;
    s.contact.restitution = 0.9;
    s.skin = 4e-3;  // (more than twice a step's travel)
    // 0.1 mm apart, closing at 200 m/s: 1.9 mm of overlap at the step's end; and a slow pair
    s.particles.push_back({1e-3, 1e-5, "g", {0, 0, 0}, {100, 0, 0}, {}, std::nullopt});
    s.particles.push_back({1e-3, 1e-5, "g", {2.1e-3, 0, 0}, {-100, 0, 0}, {}, std::nullopt});
    s.particles.push_back({1e-3, 1e-5, "g", {0, 0.01, 0}, {0.1, 0, 0}, {}, std::nullopt});
    s.particles.push_back({1e-3, 1e-5, "g", {2.0005e-3, 0.01, 0}, {-0.1, 0, 0}, {}, std::nullopt});
    const Compiled c = compile(s);
    ASSERT_TRUE(c.ok()) << c.problems[0].where << ": " << c.problems[0].what;
    State st = c.state;
    EXPECT_THROW(step(c.model, st), UnstableError);
    EXPECT_EQ(st.contacts.size(), 0u);
    EXPECT_EQ(testing::lower_counts_checked(st, "after the failed step"), 0);
    ASSERT_TRUE(st.cache && st.cache->contact.ready);  // (the list was checked, not skipped)
  }
}

TEST(Step, ANonFiniteStepLeavesTheStateAsItWas) {
  Spec s;
  s.dimension = 2;
  s.step = 1e-5;
  s.contact.kind = laws::Kind::SpringDashpot;
  s.contact.contact_time = 1e-3;
  s.contact.restitution = 0.9;
  // a body force that overflows the velocity within a few steps
  s.body_forces.push_back({{1e306, 0, 0}, {0, 0, 0}, 0.0, 0.0, {}});
  s.particles.push_back({1e-3, 1e-5, "g", {0, 0, 0}, {0, 0, 0}, {}, std::nullopt});
  s.particles.push_back({1e-3, 1e-5, "g", {0, 0.01, 0}, {0, 0, 0}, {}, std::nullopt});
  const Compiled c = compile(s);
  ASSERT_TRUE(c.ok()) << c.problems[0].what;
  State st = c.state;
  bool failed = false;
  for (int n = 0; n < 100 && !failed; ++n) {
    const std::string before = io::encode_checkpoint(c.model, {st, {}, 0.0});
    try {
      step(c.model, st);
    } catch (const UnstableError& e) {
      failed = true;
      EXPECT_NE(std::string(e.what()).find("non-finite"), std::string::npos) << e.what();
      EXPECT_TRUE(io::encode_checkpoint(c.model, {st, {}, 0.0}) == before);
    }
  }
  EXPECT_TRUE(failed);
}

TEST(Step, AParticleFasterThanTheSkinAllowsStopsTheRun) {
  // particle 1 pushed at a = 1e6 m/s^2 from rest: the step n moves it a (n - 1/2) dt^2 (Verlet's
  // kick-drift; RK4 the same for a constant force), past half the skin (0.1 mm, a tenth of the
  // radius) at n = 1e-4 / (a dt^2) + 1/2 = 100.5: the 101st step fails, leaving the State as it was
  for (const auto integ : {IntegratorKind::Verlet, IntegratorKind::RK4}) {
    Spec s;
    s.dimension = 2;
    s.step = 1e-6;
    s.integrator = integ;
    s.contact.kind = laws::Kind::SpringDashpot;
    s.contact.contact_time = 1e-4;
    s.contact.restitution = 0.9;
    s.skin = 2e-4;
    s.body_forces.push_back({{10.0, 0, 0}, {0, 0, 0}, 0.0, 0.0, {1}});
    s.particles.push_back({1e-3, 1e-5, "g", {0, 0, 0}, {0, 0, 0}, {}, std::nullopt});
    s.particles.push_back({1e-3, 1e-5, "g", {0, 0.01, 0}, {0, 0, 0}, {}, std::nullopt});
    const Compiled c = compile(s);
    ASSERT_TRUE(c.ok()) << c.problems[0].what;
    State st = c.state;
    bool failed = false;
    for (int n = 0; n < 200 && !failed; ++n) {
      const std::string before = io::encode_checkpoint(c.model, {st, {}, 0.0});
      try {
        step(c.model, st);
      } catch (const UnstableError& e) {
        failed = true;
        EXPECT_EQ(st.step, 100) << "failed in step " << st.step + 1;
        EXPECT_NE(std::string(e.what()).find("particle 1 moves 0.0001005 m"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("more than half the neighbour skin"), std::string::npos) << e.what();
        EXPECT_TRUE(io::encode_checkpoint(c.model, {st, {}, 0.0}) == before);
      }
    }
    EXPECT_TRUE(failed);
  }
}

}  // namespace
}  // namespace fracdem
