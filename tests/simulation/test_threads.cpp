// Threads change the speed, never the result: the final state's bytes (its checkpoint encoding)
// are the same for every thread count (Box2D's determinism test).
#include <gtest/gtest.h>

#include "fracdem/simulation.hpp"
#include "io/checkpoint.hpp"

namespace fracdem {
namespace {

Spec dense_box(IntegratorKind integ) {
  Spec s;
  s.dimension = 2;
  s.step = 2e-6;
  s.integrator = integ;
  s.gravity = {0, -9.81, 0};
  s.contact.kind = laws::Kind::Fractional;
  s.contact.alpha = 0.5;
  s.contact.contact_time = 1e-4;
  s.contact.restitution = 0.9;
  const double L = 0.09;
  s.walls = {{"bottom", {0, 0, 0}, {0, 1, 0}, std::nullopt},
             {"left", {0, 0, 0}, {1, 0, 0}, std::nullopt},
             {"right", {L, 0, 0}, {-1, 0, 0}, std::nullopt}};
  // 30 x 20 particles, nearly touching, shaken: hundreds of contacts from the first steps
  for (int i = 0; i < 30; ++i)
    for (int j = 0; j < 20; ++j)
      s.particles.push_back({1.4e-3,
                             1.35e-5,
                             "g",
                             {0.0015 + 0.00295 * i, 0.0015 + 0.00295 * j, 0},
                             {0.05 * ((i * 7 + j * 3) % 5 - 2), 0.05 * ((i * 3 + j * 11) % 5 - 2), 0}});
  return s;
}

TEST(Threads, SameBitsForEveryThreadCount) {
  for (auto integ : {IntegratorKind::Verlet, IntegratorKind::RK4}) {
    Compiled c = compile(dense_box(integ));
    ASSERT_TRUE(c.ok()) << c.problems[0].what;
    std::string reference;
    for (int threads : {1, 2, 3, 4}) {
      c.model.threads = threads;
      State st = c.state;
      for (int n = 0; n < 1500; ++n) step(c.model, st);
      EXPECT_GT(st.contacts.size(), 300u);  // the parallel paths were taken
      const std::string bytes = io::encode_checkpoint(c.model, {st, {}, 0.0});
      if (threads == 1)
        reference = bytes;
      else
        EXPECT_TRUE(bytes == reference) << threads << " threads differ from one";
    }
  }
}

}  // namespace
}  // namespace fracdem
