// Lees-Edwards shear (docs/model.md, "Lees-Edwards shear"). A collision through a gradient face is
// the same collision inside the box (a Galilean boost of one partner, to round-off, with friction
// and rotation, under both integrators); a sheared gas keeps its energy balance (the shear's work
// counted), resumes bit for bit and gives the same bits on any thread count; its mean velocity
// follows the imposed rate; and a dilute elastic gas's shear viscosity is kinetic theory's
// (Chapman-Enskog with Enskog's correction for density).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "checkpoint/checkpoint.hpp"
#include "fracdem/simulation.hpp"
#include "neighbor/box.hpp"

namespace fracdem {
namespace {

constexpr double kL = 0.02;

Spec box_spec(IntegratorKind integ, double rate, bool friction) {
  Spec s;
  s.dimension = 3;
  s.step = 2e-6;
  s.integrator = integ;
  s.contact.kind = laws::Kind::SpringDashpot;
  s.contact.contact_time = 1e-4;
  s.contact.restitution = 0.7;
  if (friction) s.contact.friction = 0.4, s.contact.rolling_friction = 0.05;
  DomainSpec d{{0, 0, 0}, {kL, kL, kL}, {true, true, true}};
  d.shear = ShearSpec{.rate = rate, .flow = 0, .gradient = 1, .profile = false};
  s.domain = d;
  return s;
}

struct PairEnd {
  Vec3 sep, dv, wa, wb;
  double work;
};

// two spheres meeting obliquely at about 6 ms, a at height ya, b 2.3 mm above it (through the
// upper face when it is beyond it: then b is given as that image's source, the image below's
// velocity)
PairEnd collide(IntegratorKind integ, double ya) {
  const double rate = 40.0, speed = rate * kL;
  Spec s = box_spec(integ, rate, true);
  const Vec3 a{0.010, ya, 0.010}, va{0.05, 0.2, 0.01};
  Vec3 b{0.0112, ya + 0.0042, 0.0104}, vb{-0.1, -0.15, 0.0};
  if (b.y >= kL) b.y -= kL, vb.x -= speed;  // (offset 0 at t = 0)
  s.particles.push_back({1e-3, 4e-6, "g", a, va, {0, 0, 30.0}, std::nullopt});
  s.particles.push_back({1e-3, 4e-6, "g", b, vb, {}, std::nullopt});
  Compiled c = compile(s);
  EXPECT_TRUE(c.ok()) << c.problems[0].what;
  State st = c.state;
  int touching = 0;
  for (int n = 0; n < 6000; ++n) {
    step(c.model, st);
    touching += st.contacts.size() > 0;
  }
  EXPECT_GT(touching, 20);  // they met
  const neighbor::Box box = neighbor::Box::of(c.model).at(st.time);
  const Particles& P = st.particles;
  const int ia = P.id[0] == 0 ? 0 : 1, ib = 1 - ia;
  return {box.separation(P.x[ia], P.x[ib]), box.relative_velocity(P.x[ia], P.x[ib], P.v[ib] - P.v[ia]), P.w[ia],
          P.w[ib], diagnostics(c.model, st).contact_work};
}

TEST(LeesEdwards, ACollisionThroughTheGradientFaceIsTheSameAsInside) {
  for (auto integ : {IntegratorKind::Verlet, IntegratorKind::RK4}) {
    const PairEnd in = collide(integ, 0.008), through = collide(integ, 0.0175);
    EXPECT_GT(norm(in.dv), 0.1);
    // (round-off in the positions, some 1e-15 m apart, grows through the stiff contact and
    // friction's stick and slip: 1e-10 of the velocities; a wrong image would be 0.8 m/s off)
    EXPECT_LT(norm(through.sep - in.sep), 1e-12) << "separation";
    EXPECT_LT(norm(through.dv - in.dv), 1e-10) << "relative velocity";
    EXPECT_LT(norm(through.wa - in.wa) + norm(through.wb - in.wb), 1e-7) << "spins";
    EXPECT_NEAR(through.work, in.work, 1e-9 * std::abs(in.work));
    EXPECT_GT(std::abs(in.work), 0.0);
  }
}

// a checkpoint taken while a contact joins a particle to an image (the offset some millimetres)
// reads back as consistent, and the run resumed from it is the uninterrupted one
TEST(LeesEdwards, ACheckpointWithAContactThroughAFaceResumesBitForBit) {
  const double rate = 40.0, speed = rate * kL;
  Spec s = box_spec(IntegratorKind::Verlet, rate, true);
  s.particles.push_back({1e-3, 4e-6, "g", {0.010, 0.0175, 0.010}, {0.05, 0.2, 0.01}, {0, 0, 30.0}, std::nullopt});
  s.particles.push_back({1e-3, 4e-6, "g", {0.0112, 0.0017, 0.0104}, {-0.1 - speed, -0.15, 0.0}, {}, std::nullopt});
  Compiled c = compile(s);
  ASSERT_TRUE(c.ok()) << c.problems[0].what;
  State st = c.state;
  int n = 0;
  while (st.contacts.size() == 0 && n < 10000) step(c.model, st), ++n;
  for (int q = 0; q < 20; ++q) step(c.model, st);
  ASSERT_EQ(st.contacts.size(), 1u);
  const neighbor::Box box = neighbor::Box::of(c.model).at(st.time);
  ASSERT_NE(box.image_of(st.particles.x[0], st.particles.x[1]), 0);  // through the face
  ASSERT_GT(box.offset, 2e-3);
  io::Checkpoint back = io::decode_checkpoint(io::encode_checkpoint(c.model, {st, {}, 0.0}), "ck.fdc", c.model);
  for (int q = 0; q < 2000; ++q) step(c.model, st), step(c.model, back.state);
  EXPECT_TRUE(io::encode_checkpoint(c.model, {back.state, {}, 0.0}) == io::encode_checkpoint(c.model, {st, {}, 0.0}));
}

// a frictional gas of 512 spheres in the sheared box (or the same box without shear)
Spec gas(IntegratorKind integ, bool sheared) {
  Spec s = box_spec(integ, 30.0, true);
  s.domain->shear->profile = true;
  if (!sheared) s.domain->shear.reset();
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j)
      for (int k = 0; k < 8; ++k)
        s.particles.push_back({8e-4,
                               2e-6,
                               "g",
                               {0.0012 + 0.0025 * i, 0.0012 + 0.0025 * j, 0.0012 + 0.0025 * k},
                               {u(rng), u(rng), u(rng)},
                               {},
                               std::nullopt});
  return s;
}

// (without shear too: RK4 once renumbered its contacts inside a step, between the stages that
// keep scratch by contact slot and the passes that read it, so a resumed run differed)
TEST(LeesEdwards, ShearedGasBalancesItsEnergyResumesBitForBitOnAnyThreadCount) {
  for (bool sheared : {true, false})
    for (auto integ : {IntegratorKind::Verlet, IntegratorKind::RK4}) {
      Compiled c = compile(gas(integ, sheared));
      ASSERT_TRUE(c.ok()) << c.problems[0].what;
      State whole = c.state;
      for (int n = 0; n < 1500; ++n) step(c.model, whole);
      const Diagnostics d = diagnostics(c.model, whole);
      if (sheared) {
        EXPECT_GT(d.external_work, 1e-3 * d.kinetic);  // the shear did work
      }
      EXPECT_LT(std::abs(d.energy_error), 2e-4 * d.energy_scale) << "error " << d.energy_error;
      const std::string reference = io::encode_checkpoint(c.model, {whole, {}, 0.0});
      // resumed half way, on two threads
      State first = c.state;
      for (int n = 0; n < 700; ++n) step(c.model, first);
      io::Checkpoint back = io::decode_checkpoint(io::encode_checkpoint(c.model, {first, {}, 0.0}), "ck.fdc", c.model);
      for (int n = 700; n < 1500; ++n) step(c.model, back.state);
      EXPECT_TRUE(io::encode_checkpoint(c.model, {back.state, {}, 0.0}) == reference) << "resumed";
      c.model.threads = 2;
      State two = c.state;
      for (int n = 0; n < 1500; ++n) step(c.model, two);
      c.model.threads = 1;
      EXPECT_TRUE(io::encode_checkpoint(c.model, {two, {}, 0.0}) == reference) << "two threads";
    }
}

// A dilute elastic gas (volume fraction 0.05) sheared at a rate well below its collision
// frequency: -(s_xy + k_xy) / rate against Enskog's viscosity at the gas's temperature, sampled
// every 5 ms after a transient. The profile's slope is the rate.
TEST(LeesEdwards, DiluteGasViscosityIsKineticTheorys) {
  const double r = 5e-4, m = 5e-7, rate = 5.0;
  const int side = 10;
  const double L = 0.0219, V = L * L * L;  // 1000 spheres, volume fraction 0.0498
  Spec s;
  s.dimension = 3;
  s.step = 4e-5;
  s.contact.kind = laws::Kind::SpringDashpot;
  s.contact.contact_time = 1e-3;
  s.contact.restitution = 1.0;
  DomainSpec d{{0, 0, 0}, {L, L, L}, {true, true, true}};
  d.shear = ShearSpec{.rate = rate, .flow = 0, .gradient = 1, .profile = true};
  s.domain = d;
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < side; ++j)
      for (int k = 0; k < side; ++k)
        s.particles.push_back(
            {r, m, "g", Vec3{i + 0.5, j + 0.5, k + 0.5} * (L / side), {u(rng), u(rng), u(rng)}, {}, std::nullopt});
  Compiled c = compile(s);
  ASSERT_TRUE(c.ok()) << c.problems[0].what;
  c.model.threads = 2;
  State st = c.state;
  const double nu = 1000 * 4.0 / 3.0 * M_PI * r * r * r / V;
  const double g0 = (1.0 - 0.5 * nu) / std::pow(1.0 - nu, 3), bn = 4.0 * nu;
  const double enskog = 1.0 / g0 + 0.8 * bn + 0.761 * bn * bn * g0;  // eta / eta_0 (Chapman and Cowling)
  double ratio = 0.0, slope = 0.0;
  int samples = 0;
  for (int n = 1; n <= 22500; ++n) {  // 0.9 s
    step(c.model, st);
    if (n % 125 != 0 || n < 2500) continue;
    const Diagnostics dg = diagnostics(c.model, st);
    const auto& ks = dg.kinetic_stress;
    const double kT = (ks[0] + ks[1] + ks[2]) / 3.0 * V / 1000.0;
    const double eta0 = 1.016 * 5.0 / (16.0 * 4.0 * r * r) * std::sqrt(m * kT / M_PI);
    ratio += -(dg.stress[5] + ks[5]) / rate / (eta0 * enskog);
    // the profile: the least-squares slope of v_x on y
    double sy = 0, sv = 0, syy = 0, syv = 0;
    const auto& P = st.particles;
    for (std::size_t i = 0; i < P.size(); ++i)
      sy += P.x[i].y, sv += P.v[i].x, syy += P.x[i].y * P.x[i].y, syv += P.x[i].y * P.v[i].x;
    const double np = static_cast<double>(P.size());
    slope += (syv - sy * sv / np) / (syy - sy * sy / np);
    ++samples;
  }
  ratio /= samples, slope /= samples;
  EXPECT_NEAR(ratio, 1.0, 0.1) << "eta / eta_Enskog";
  EXPECT_NEAR(slope / rate, 1.0, 0.05);
  RecordProperty("viscosity_over_enskog", std::to_string(ratio));
}

}  // namespace
}  // namespace fracdem
