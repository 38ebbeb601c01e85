// set_particles(): particles moved or given velocities between steps. A State edited at the start
// runs to the same bits as one compiled with those values; every refusal leaves the State as it was.
#include <gtest/gtest.h>

#include "checkpoint/checkpoint.hpp"
#include "fracdem/simulation.hpp"

namespace fracdem {
namespace {

constexpr double kR = 1.0e-3, kMass = 1.0e-5;

// two spheres on the x axis in a bounded box with a floor below them, no gravity
Spec two(double x0, double v0, double x1) {
  Spec s;
  s.dimension = 3;
  s.step = 1e-6;
  s.contact.kind = laws::Kind::SpringDashpot;
  s.contact.contact_time = 1e-4;
  s.contact.restitution = 0.5;
  s.domain = DomainSpec{{-0.01, -0.01, -0.01}, {0.01, 0.01, 0.01}, {false, false, false}};
  s.walls.push_back({"floor", {0, 0, -0.002}, {0, 0, 1}, std::nullopt});
  s.particles.push_back({kR, kMass, "grain", {x0, 0, 0}, {v0, 0, 0}, {}, std::nullopt});
  s.particles.push_back({kR, kMass, "grain", {x1, 0, 0}, {0, 0, 0}, {}, std::nullopt});
  return s;
}

std::string bytes(const Model& m, const State& st) { return io::encode_checkpoint(m, {st, {}, 0.0}); }

TEST(Edit, AnEditedStateRunsAsTheOneCompiledSo) {
  const Compiled a = compile(two(-0.005, 0.0, 0.0025)), b = compile(two(-0.003, 0.2, 0.0025));
  ASSERT_TRUE(a.ok() && b.ok());
  State st = a.state;
  const std::vector<std::int64_t> ids{0};
  const std::vector<Vec3> x{{-0.003, 0, 0}}, v{{0.2, 0, 0}};
  set_particles(a.model, st, ids, &x, &v);
  State ref = b.state;
  // the pair touches once the 3.5 mm gap is closed at 0.2 m/s (17.5 ms): run through the contact
  std::int64_t begun_at = -1;
  for (int n = 0; n < 20000; ++n) {
    step(a.model, st), step(b.model, ref);
    for (const auto& e : st.events)
      if (e.type == ContactEvent::Type::Begin) {
        begun_at = n;
        EXPECT_NEAR(e.time, 0.0035 / 0.2, 1e-12);
      }
    st.events.clear(), ref.events.clear();
  }
  EXPECT_GE(begun_at, 0);
  // the kinetic energy the edit brought in is counted: the balance closes to Verlet's O(dt^2)
  EXPECT_DOUBLE_EQ(st.inserted_kinetic, 0.5 * kMass * 0.04);
  const Diagnostics d = diagnostics(a.model, st);
  EXPECT_LT(std::abs(d.energy_error), 1e-4 * st.inserted_kinetic);
  // the same bits as the run compiled with those values, but for that account (it started with them)
  st.inserted_kinetic = 0.0, st.initial_kinetic = ref.initial_kinetic;
  EXPECT_EQ(bytes(a.model, st), bytes(a.model, ref));
}

TEST(Edit, EveryRefusalLeavesTheStateAsItWas) {
  const Compiled c = compile(two(-0.005, 0.0, 0.0025));
  State st = c.state;
  const std::string before = bytes(c.model, st);
  const auto refused = [&](std::vector<std::int64_t> ids, std::vector<Vec3> x, const char* what) {
    try {
      set_particles(c.model, st, ids, &x, nullptr);
      ADD_FAILURE() << "accepted: " << what;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
    EXPECT_EQ(bytes(c.model, st), before);
  };
  refused({0}, {{0.0015, 0, 0}}, "would overlap particle 1");
  refused({0}, {{0, 0, -0.0015}}, "would overlap wall 0");
  refused({0}, {{0.02, 0, 0}}, "outside the domain on axis 0");
  refused({0}, {{NAN, 0, 0}}, "finite");
  refused({7}, {{0, 0, 0}}, "particle 7: not in the run");
  // both moved at once: checked against each other's new places
  refused({0, 1}, {{0.004, 0, 0}, {0.005, 0, 0}}, "would overlap particle");
  // a particle in a contact is not moved
  const Compiled t = compile(two(-0.0021, 0.2, 0.0));
  State s2 = t.state;
  for (int n = 0; n < 550; ++n) step(t.model, s2);  // touching from step 500 for about 100
  ASSERT_GT(s2.contacts.size(), 0u);
  const std::vector<Vec3> v{{0, 0, 0}};
  EXPECT_THROW(set_particles(t.model, s2, {0}, nullptr, &v), std::invalid_argument);
}

}  // namespace
}  // namespace fracdem
