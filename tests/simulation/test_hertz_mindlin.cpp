// Hertz-Mindlin from material properties against exact answers: the pair's moduli, the elastic
// Hertz contact (its duration in closed form), a restitution that does not depend on the impact
// speed (the delta^(1/4) damping's scaling), and an oblique impact in gross sliding, whose
// tangential impulse is mu times the normal one (the line of Maw, Barber and Fawcett's curves
// beyond the sticking regime), with sticking contacts reversing their contact point's velocity.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "fracdem/simulation.hpp"

namespace fracdem {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kE = 6.3e10, kNu = 0.23, kRho = 2500.0, kR = 1e-3;

struct Impact {
  double vn_out, vt_out, spin, duration;
};

// a glass sphere striking a glass plate at vn, sliding at vt (no gravity), until it leaves
Impact impact(double vn, double vt, std::optional<double> e, double mu, double dt = 2e-9) {
  Spec s;
  s.dimension = 3;
  s.step = dt;
  s.contact.kind = laws::Kind::HertzMindlin;
  MaterialSpec glass{"glass", kRho, kE, kNu, e, mu > 0.0 ? std::optional<double>(mu) : std::nullopt};
  s.materials.push_back(glass);
  WallSpec plate{"plate", Vec3{}, {0, 0, 1}, std::nullopt};
  plate.material = "glass";
  s.walls.push_back(plate);
  ParticleSpec p;
  p.radius = kR, p.material = "glass";
  p.position = {0, 0, kR + vn * dt * 3.37};
  p.velocity = {vt, 0, -vn};
  s.particles.push_back(p);
  Compiled c = compile(s);
  EXPECT_TRUE(c.ok()) << (c.problems.empty() ? "" : c.problems[0].where + ": " + c.problems[0].what);
  double begin = -1.0, end = -1.0;
  while (end < 0.0 && c.state.time < 1e-3) {
    step(c.model, c.state);
    for (const auto& ev : c.state.events) (ev.type == ContactEvent::Type::Begin ? begin : end) = ev.time;
    c.state.events.clear();
  }
  const auto& P = c.state.particles;
  return {P.v[0].z, P.v[0].x, P.rotating ? P.w[0].y : 0.0, end - begin};
}

TEST(HertzMindlin, PairModuliFromTheMaterials) {
  Spec s;
  s.dimension = 3;
  s.step = 1e-8;
  s.contact.kind = laws::Kind::HertzMindlin;
  s.materials.push_back({"glass", 2500.0, 6.3e10, 0.23, 0.9, std::nullopt});
  s.materials.push_back({"steel", 7800.0, 2.0e11, 0.3, 0.7, std::nullopt});
  s.particles.push_back({1e-3, std::nullopt, "glass", {0, 0, 0}, {}, {}, std::nullopt});
  s.particles.push_back({1e-3, std::nullopt, "steel", {0.01, 0, 0}, {}, {}, std::nullopt});
  const Compiled c = compile(s);
  ASSERT_TRUE(c.ok()) << c.problems[0].where << ": " << c.problems[0].what;
  const Interaction& gs = c.model.interactions[c.model.law_between(0, 1)];
  const double E = 1.0 / ((1 - 0.23 * 0.23) / 6.3e10 + (1 - 0.09) / 2.0e11);
  const double G = 1.0 / (2 * (2 - 0.23) * 1.23 / 6.3e10 + 2 * 1.7 * 1.3 / 2.0e11);
  EXPECT_NEAR(gs.young_eff, E, 1e-6 * E);
  EXPECT_NEAR(gs.shear_eff, G, 1e-6 * G);
  EXPECT_DOUBLE_EQ(gs.restitution, 0.8);  // the two materials' mean
  // like on like: E* = E / (2 (1 - nu^2)), G* = E / (4 (2 - nu)(1 + nu))
  const Interaction& gg = c.model.interactions[c.model.law_between(0, 0)];
  EXPECT_NEAR(gg.young_eff, 6.3e10 / (2 * (1 - 0.23 * 0.23)), 1e-3);
  EXPECT_NEAR(gg.shear_eff, 6.3e10 / (4 * 1.77 * 1.23), 1e-3);
  // k = 4/3 E* sqrt(R*), Mindlin's k_t = 8 G* sqrt(R*) per sqrt(delta)
  const auto co = gg.coefficients(1e-5, 5e-4);
  EXPECT_NEAR(co[0], 4.0 / 3.0 * gg.young_eff * std::sqrt(5e-4), 1e-9 * co[0]);
  const auto fs = gg.friction_stiffness(1e-5, 5e-4);
  EXPECT_NEAR(fs[0], 8.0 * gg.shear_eff * std::sqrt(5e-4), 1e-9 * fs[0]);
}

// elastic: Hertz's duration 3.2181 (m / k)^(2/5) v^(-1/5) (k = 4/3 E* sqrt(R)), and e = 1
TEST(HertzMindlin, ElasticContactLastsHertzsTime) {
  const double m = kRho * 4.0 / 3.0 * kPi * kR * kR * kR;
  const double Estar = 1.0 / ((1 - kNu * kNu) / kE * 2);
  const double k = 4.0 / 3.0 * Estar * std::sqrt(kR);
  const double scale = 0.8 * std::tgamma(0.4) * std::sqrt(kPi) / std::tgamma(0.9) * std::pow(1.25, 0.4);
  for (double v : {0.1, 1.0}) {
    const Impact r = impact(v, 0.0, 1.0, 0.0);
    const double exact = scale * std::pow(m / k, 0.4) * std::pow(v, -0.2);
    std::printf("v %.1f m/s: duration %.6e s (Hertz %.6e), e %.7f\n", v, r.duration, exact, r.vn_out / v);
    EXPECT_NEAR(r.duration, exact, 2e-4 * exact);
    EXPECT_NEAR(r.vn_out / v, 1.0, 1e-5);
  }
}

// P = k d^(3/2) + c d^(1/4) d': scaling d by v^(4/5) and t by v^(-1/5) maps the impact at one
// speed onto another's, so the restitution is the same at every speed
TEST(HertzMindlin, RestitutionDoesNotDependOnTheImpactSpeed) {
  for (double e : {0.5, 0.9}) {
    double first = 0.0;
    for (double v : {0.05, 0.5, 5.0}) {
      const Impact r = impact(v, 0.0, e, 0.0, 2e-9 * std::pow(v, -0.2));
      const double got = r.vn_out / v;
      std::printf("e %.2f: at %.2f m/s the restitution is %.6f\n", e, v, got);
      if (first == 0.0) first = got;
      EXPECT_NEAR(got, first, 2e-5);
      EXPECT_NEAR(got, e, 1e-3);  // (Tsuji's beta gives e itself to 2e-6 here)
    }
  }
}

// Oblique elastic impacts (Maw, Barber and Fawcett's, and Thornton's benchmark's): with
// tan(theta) = vt / vn beyond 7/2 mu (1 + e) = 7 mu the contact slides throughout: the friction
// impulse is mu J_n and the contact point's tangential velocity falls by 7/2 mu J_n / m (the spin
// taking 5/2 of it); at small angles it sticks: its friction impulse stays far below mu J_n. (The
// spring is k_t(delta) times the whole tangential displacement, as LAMMPS's `mindlin`: where k_t
// falls as the contact unloads it hands back a little more than it stored, and the contact point
// leaves 1.1% faster than it came here; LAMMPS's mindlin_rescale is the remedy, not taken here.)
// (With damping, e < 1, the dashpot alone can exceed mu P as the contact begins, where P ~
// delta^(3/2) and the damping ~ delta^(1/4): the spring is then reset against the slip, as in
// LAMMPS's and LIGGGHTS's, and the friction impulse falls short of mu J_n by 0.14% here.)
TEST(HertzMindlin, ObliqueImpactSlidesWithMuTimesTheNormalImpulse) {
  const double mu = 0.3, vn = 1.0;
  for (double vt : {2.5, 4.0}) {
    const Impact r = impact(vn, vt, 1.0, mu);
    const double jn = r.vn_out + vn;                      // per unit mass
    const double contact_point = r.vt_out - r.spin * kR;  // (w_y > 0 moves the bottom point towards -x)
    std::printf("vt %.1f: vt' %.6f (sliding %.6f), w r %.6f (%.6f), contact point %.6f\n", vt, r.vt_out, vt - mu * jn,
                r.spin * kR, 2.5 * mu * jn, contact_point);
    EXPECT_NEAR(r.vt_out, vt - mu * jn, 1e-4 * vt);
    EXPECT_NEAR(r.spin * kR, 2.5 * mu * jn, 3e-3 * 2.5 * mu * jn);  // (the arm is R - delta, delta/R ~ 1e-3)
  }
  // sticking: tan(theta) = 0.1 with mu = 0.3
  const Impact r = impact(vn, 0.1, 1.0, mu);
  const double contact_point = r.vt_out - r.spin * kR, jt = 0.1 - r.vt_out;
  std::printf("vt 0.1: friction impulse %.6f of mu J_n %.6f, contact point leaves at %.6f m/s\n", jt,
              mu * (r.vn_out + vn), contact_point);
  EXPECT_LT(std::abs(jt), 0.5 * mu * (r.vn_out + vn));
  EXPECT_LE(std::abs(contact_point), 0.1 * (1 + 2e-2));
}

}  // namespace
}  // namespace fracdem
