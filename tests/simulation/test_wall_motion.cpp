// Moving walls against exact answers: a velocity table integrated exactly, a rigid rotation, a
// moving plane's restitution, a sphere in a rotating drum, a servo wall holding its force.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "fracdem/simulation.hpp"
#include "walls/motion.hpp"

namespace fracdem {
namespace {

constexpr double kPi = std::numbers::pi;

Spec base(int dim, double dt) {
  Spec s;
  s.dimension = dim;
  s.step = dt;
  s.contact.kind = laws::Kind::SpringDashpot;
  s.contact.contact_time = 1e-4, s.contact.restitution = 0.8;
  return s;
}

Compiled compiled(const Spec& s) {
  Compiled c = compile(s);
  EXPECT_TRUE(c.ok()) << (c.problems.empty() ? "" : c.problems[0].where + ": " + c.problems[0].what);
  return c;
}

// v(t) through (0.1, 1), (0.3, 3), (0.4, -1), held outside: its integral from the start time 0
Vec3 table_offset(double t) {
  const auto piece = [](double t0, double v0, double a, double t1) {
    return v0 * (t1 - t0) + 0.5 * a * (t1 - t0) * (t1 - t0);
  };
  double x;
  if (t <= 0.1)
    x = t;
  else if (t <= 0.3)
    x = 0.1 + piece(0.1, 1.0, 10.0, t);
  else if (t <= 0.4)
    x = 0.1 + piece(0.1, 1.0, 10.0, 0.3) + piece(0.3, 3.0, -40.0, t);
  else
    x = 0.1 + piece(0.1, 1.0, 10.0, 0.3) + piece(0.3, 3.0, -40.0, 0.4) - (t - 0.4);
  return {x, 0.0, 0.0};
}

TEST(WallMotion, VelocityTableIsIntegratedExactly) {
  Spec s = base(1, 1e-6);
  WallSpec ws{"piston", {0.0}, {1.0}, std::nullopt};
  ws.velocity = VelocitySpec{{0.1, 0.3, 0.4}, {{1.0}, {3.0}, {-1.0}}};
  s.walls.push_back(ws);
  s.particles.push_back({1e-3, 1e-5, "grain", {1.0}, {}, {}, std::nullopt});
  const Compiled c = compiled(s);
  const Wall& w = c.model.walls[0];
  for (double t : {0.05, 0.1, 0.2, 0.3, 0.35, 0.4, 0.7}) {
    EXPECT_NEAR(w.offset(t).x, table_offset(t).x, 1e-15) << t;
    const double h = 1e-6;
    EXPECT_NEAR(w.velocity(t).x, (table_offset(t + h).x - table_offset(t - h).x) / (2 * h), 1e-4) << t;
  }
}

TEST(WallMotion, RotationIsRigidAndItsVelocityTheRateOfThePosition) {
  Spec s = base(3, 1e-6);
  WallSpec ws{"paddle", {0.1, 0.0, 0.0}, {0.0, 0.0, 1.0}, std::nullopt};
  ws.rotation = RotationSpec{{0.0, 0.05, 0.0}, Vec3{1.0, 1.0, 0.0}, 2.0};
  s.walls.push_back(ws);
  s.particles.push_back({1e-3, 1e-5, "grain", {0.0, 0.0, 1.0}, {}, {}, std::nullopt});
  const Compiled c = compiled(s);
  const Wall& w = c.model.walls[0];
  const Vec3 xb{0.3, -0.2, 0.15}, centre{0.0, 0.05, 0.0};
  for (double t : {0.0, 0.4, 1.3}) {
    const walls::Pose p = walls::pose(w, WallState{}, 0.0, t);
    const Vec3 x = p.point_to_world(xb);
    EXPECT_NEAR(norm(p.to_wall(x) - xb), 0.0, 1e-15);
    EXPECT_NEAR(norm(x - centre), norm(xb - centre), 1e-15);  // rigid about the axis
    const double h = 1e-6;
    const Vec3 rate = (walls::pose(w, WallState{}, 0.0, t + h).point_to_world(xb) -
                       walls::pose(w, WallState{}, 0.0, t - h).point_to_world(xb)) *
                      (0.5 / h);
    EXPECT_NEAR(norm(rate - p.surface_velocity(x)), 0.0, 1e-8);
  }
  const walls::Pose q = walls::pose(w, WallState{}, 0.0, kPi / 2);  // a half turn about (1, 1, 0)
  const Vec3 turned = q.point_to_world(Vec3{0.0, 0.05, 1.0});       // a point on the z axis above the centre
  EXPECT_NEAR(turned.z, -1.0, 1e-14);
}

// A plane moving at u into a particle at rest: in the plane's frame an impact at u with the
// law's restitution e (exact for the spring-dashpot from (t_c, e)), so it leaves at (1 + e) u.
TEST(WallMotion, MovingPlaneLaunchesAParticleAtOnePlusEu) {
  double err[2];
  for (int k = 0; k < 2; ++k) {
    Spec s = base(1, 2e-6 / (1 << k));
    WallSpec ws{"piston", {0.0}, {1.0}, std::nullopt};
    ws.velocity = VelocitySpec{{}, {{0.2}}};
    s.walls.push_back(ws);
    s.particles.push_back({1e-3, 1e-5, "grain", {1.0137e-3}, {}, {}, std::nullopt});
    Compiled c = compiled(s);
    while (c.state.time < 1e-3) step(c.model, c.state);
    err[k] = std::abs(c.state.velocity(0).x - 1.8 * 0.2) / 0.36;
    const auto d = diagnostics(c.model, c.state);
    std::printf("dt %.1e: v = %.8f (exact 0.36, rel err %.2e), energy error %.2e of %.2e J\n", c.model.dt,
                c.state.velocity(0).x, err[k], d.energy_error, d.energy_scale);
    EXPECT_LT(std::abs(d.energy_error), 1e-5 * d.energy_scale);
    EXPECT_NEAR(c.model.walls[0].offset(c.state.time).x, 0.2 * c.state.time, 1e-15);
  }
  EXPECT_LT(err[1], 2e-4);
  EXPECT_LT(err[1], 0.5 * err[0]);  // converging
}

// A sphere in a 2-D drum turning slowly at W rolls in place, its surface matching the drum's
// (w = W R / (r - delta)): without rolling resistance at the bottom; with rolling resistance mu_r
// where gravity's pull along the wall balances the rolling torque at its limit (the sphere turns
// faster than the drum): tan(theta) = mu_r r / (r - delta). Started there, rolling, it stays.
TEST(WallMotion, SphereInARotatingDrum) {
  const double Rd = 0.02, r = 2e-3, m = 1e-5, W = 0.5, g = 9.81;
  for (double mu_r : {0.0, 0.05}) {
    for (auto integ : {IntegratorKind::Verlet, IntegratorKind::RK4}) {
      Spec s = base(2, 2e-6);
      s.integrator = integ;
      s.gravity = {0, -g, 0};
      s.contact.restitution = 0.3, s.contact.friction = 0.5, s.contact.rolling_friction = mu_r;
      s.contact.tangential_damping = 0.01;
      WallSpec ws;
      ws.name = "drum";
      ws.kind = WallKind::Cylinder;
      ws.radius = Rd;
      ws.side = WallSide::Inner;
      ws.rotation = RotationSpec{{0.0, 0.0}, std::nullopt, W};
      s.walls.push_back(ws);
      const double le = std::log(0.3), k = m * (kPi * kPi + le * le) / (1e-4 * 1e-4);
      const double th = std::atan(mu_r), d0 = m * g * std::cos(th) / k, rho = Rd - r;  // touching: it settles by d0
      ParticleSpec p{r,           m, "grain", {rho * std::sin(th), -rho * std::cos(th)}, {}, {0, 0, W * Rd / (r - d0)},
                     std::nullopt};
      s.particles.push_back(p);
      Compiled c = compiled(s);
      while (c.state.time < 0.1) step(c.model, c.state);
      const Vec3 x = c.state.position(0);
      const double delta = r - (Rd - norm(x));
      const double theta = std::atan2(x.x, -x.y);
      const double spin = c.state.particles.w[0].z;
      const auto d = diagnostics(c.model, c.state);
      std::printf(
          "mu_r %.2f %s: theta %.6f (exact %.6f), spin %.5f (no slip %.5f), |v| %.1e, energy error %.1e of "
          "%.1e J\n",
          mu_r, integ == IntegratorKind::RK4 ? "rk4" : "verlet", theta, std::atan(mu_r * r / (r - delta)), spin,
          W * Rd / (r - delta), norm(c.state.velocity(0)), d.energy_error, d.energy_scale);
      EXPECT_NEAR(theta, std::atan(mu_r * r / (r - delta)), 1e-3 * std::max(mu_r, 0.01));
      EXPECT_NEAR(spin, W * Rd / (r - delta), 1e-4 * W * Rd / r);
      if (integ == IntegratorKind::Verlet) {
        EXPECT_LT(std::abs(d.energy_error), 1e-4 * d.energy_scale);
      }
    }
  }
}

// One particle between a fixed floor and a servo plate pressing along -x at a target force: the
// plate settles where the particle pushes back with that force (the error decays as
// exp(-gain k t), k = k_n / 2 the two springs in series: 283/s here), and the floor feels it too.
TEST(WallMotion, ServoWallHoldsItsForce) {
  const double F = 1e-3;
  Spec s = base(1, 1e-6);
  s.contact.restitution = 0.3;
  s.walls.push_back({"floor", {0.0}, {1.0}, std::nullopt});
  WallSpec ws{"press", {2.0001e-3}, {-1.0}, std::nullopt};
  ServoSpec sv;
  sv.force = F, sv.gain = 0.05, sv.max_speed = 0.01;
  ws.servo = sv;
  s.walls.push_back(ws);
  s.particles.push_back({1e-3, 1e-5, "grain", {1e-3}, {}, {}, std::nullopt});
  Compiled c = compiled(s);
  while (c.state.time < 0.08) step(c.model, c.state);
  const auto loads = wall_loads(c.model, c.state);
  std::printf("servo: force on it %.9e N (target %.3e), on the floor %.9e N, at x = %.9e m\n", loads[1].force.x, F,
              loads[0].force.x, loads[1].point.x);
  EXPECT_NEAR(loads[1].force.x, F, 1e-6 * F);
  EXPECT_NEAR(loads[0].force.x, -F, 1e-6 * F);
  EXPECT_NEAR(c.state.walls[1].velocity.x, 0.0, 1e-8);
  // the stress form: a plane's area is the domain's cross-section
  Spec s2 = base(2, 1e-6);
  s2.domain = DomainSpec{{0.0, 0.0}, {0.02, 0.05}};
  WallSpec top{"top", {0.0, 0.04}, {0.0, -1.0}, std::nullopt};
  ServoSpec st;
  st.stress = 10.0, st.gain = 1e-3, st.max_speed = 0.01;
  top.servo = st;
  s2.walls.push_back(top);
  s2.particles.push_back({1e-3, 1e-5, "grain", {0.01, 0.01}, {}, {}, std::nullopt});
  const Compiled c2 = compiled(s2);
  EXPECT_NEAR(c2.model.walls[0].target, 10.0 * 0.02, 1e-15);
  EXPECT_NEAR(c2.model.walls[0].gain, 1e-3 / 0.02, 1e-15);
}

}  // namespace
}  // namespace fracdem
