// The vector overlap (contact.overlap: vector, the paper's eqs. 4-5: P = K D^a zeta, zeta = delta e,
// each component with its own history): the same results as the normal form where the line of
// centres keeps its direction, the force of a turning contact against the Caputo derivative of
// zeta computed independently by quadrature, convergence in dt, and what it conserves.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "fracdem/simulation.hpp"
#include "support/impact.hpp"

namespace fracdem {
namespace {

constexpr double kMass = 1.35e-5, kRadius = 1.4e-3, kSpeed = 0.21;

LawSpec fractional(double a, Overlap form, fractional::Scheme scheme = fractional::Scheme::Fast) {
  LawSpec law;
  law.kind = laws::Kind::Fractional;
  law.alpha = a;
  law.contact_time = 1e-4;
  law.restitution = 0.9;
  law.history = scheme;
  law.overlap = form;
  return law;
}

// two equal discs, the second at rest, the first moving along x at kSpeed with impact parameter
// b (in units of the touching distance 2 r); the contact begins 0.37 of a step into the 11th step
Spec oblique(const LawSpec& law, double dt, double b, IntegratorKind integ = IntegratorKind::Verlet,
             bool rotate = false) {
  Spec s;
  s.dimension = 2;
  s.step = dt;
  s.integrator = integ;
  s.contact = law;
  const double R = 2 * kRadius, y = b * R, x = std::sqrt(R * R - y * y) + kSpeed * dt * 10.37;
  const std::optional<double> inertia = rotate ? std::optional<double>(0.5 * kMass * kRadius * kRadius) : std::nullopt;
  s.particles.push_back({kRadius, kMass, "grain", {-x, -y, 0}, {kSpeed, 0, 0}, {}, inertia});
  s.particles.push_back({kRadius, kMass, "grain", {0, 0, 0}, {0, 0, 0}, {}, inertia});
  return s;
}

Compiled build(const Spec& s) {
  Compiled c = compile(s);
  EXPECT_TRUE(c.ok()) << (c.problems.empty() ? "" : c.problems[0].what);
  return c;
}

// run until the contact has ended and the pair moved apart by a few steps; `turn`: the angle the
// line of centres turned through while they touched, rad
State collide(const Compiled& c, double limit = 3e-2, double* turn = nullptr) {
  State st = c.state;
  bool ended = false;
  double t_end = 0;
  Vec3 e0;
  const auto e = [&] { return st.particles.x[1] - st.particles.x[0]; };
  while (st.time < limit) {
    step(c.model, st);
    for (const auto& ev : st.events) {
      if (ev.type == ContactEvent::Type::Begin) e0 = e();
      if (ev.type == ContactEvent::Type::End && !ended) {
        ended = true, t_end = ev.time;
        if (turn) *turn = std::acos(dot(e0, e()) / (norm(e0) * norm(e())));
      }
    }
    st.events.clear();
    if (ended && st.time > t_end + 5 * c.model.dt) break;
  }
  EXPECT_TRUE(ended);
  return st;
}

double angular_momentum(const State& st) {  // about the origin, orbital and spin (z)
  double L = 0;
  for (std::size_t i = 0; i < st.particles.size(); ++i) {
    const auto& ps = st.particles;
    L += ps.mass[i] * cross(ps.x[i], ps.v[i]).z;
    if (ps.rotating) L += ps.w[i].z / ps.inv_inertia[i];
  }
  return L;
}

TEST(VectorOverlap, OneDimensionGivesTheNormalForm) {
  for (const bool pair : {false, true})
    for (const auto integ : {IntegratorKind::Verlet, IntegratorKind::RK4}) {
      const double dt = 1e-6;
      const Compiled cv =
          build(testing::binary_contact(fractional(0.3, Overlap::Vector), dt, pair, integ, kRadius, kMass, kSpeed));
      const Compiled cn =
          build(testing::binary_contact(fractional(0.3, Overlap::Normal), dt, pair, integ, kRadius, kMass, kSpeed));
      State a = cn.state, b = cv.state;
      for (int n = 0; n < 400; ++n) step(cn.model, a), step(cv.model, b);  // through the contact and after
      // (a wall's normal is exact, a pair's e = d / |d| within an ulp of 1: the same bits, or round-off)
      const double tol = pair ? 1e-14 : 0.0;
      for (std::size_t i = 0; i < a.particles.size(); ++i) {
        EXPECT_NEAR(a.particles.x[i].x, b.particles.x[i].x, tol * kRadius) << pair << " " << static_cast<int>(integ);
        EXPECT_NEAR(a.particles.v[i].x, b.particles.v[i].x, tol * kSpeed) << pair << " " << static_cast<int>(integ);
      }
      EXPECT_NEAR(diagnostics(cn.model, a).contact_work, diagnostics(cv.model, b).contact_work,
                  tol * a.initial_kinetic);
    }
}

TEST(VectorOverlap, HeadOnAgreesWithTheNormalFormToRoundOff) {
  // b = 0: the line of centres keeps its direction; the hit turned to lie along (3, 4) / 5. At
  // a = 0.5 the pair stays together (cohesion): 2 ms of it
  for (const auto integ : {IntegratorKind::Verlet, IntegratorKind::RK4}) {
    State out[2];
    for (const auto form : {Overlap::Normal, Overlap::Vector}) {
      Spec s = oblique(fractional(0.5, form), 1e-6, 0.0, integ);
      for (auto& p : s.particles) {
        const Vec3 x = p.position, v = p.velocity;
        p.position = {0.6 * x.x - 0.8 * x.y, 0.8 * x.x + 0.6 * x.y, 0};
        p.velocity = {0.6 * v.x - 0.8 * v.y, 0.8 * v.x + 0.6 * v.y, 0};
      }
      const Compiled c = build(s);
      State& st = out[static_cast<int>(form)];
      st = c.state;
      for (int n = 0; n < 2000; ++n) step(c.model, st);
      EXPECT_EQ(st.contacts.size(), 1u);
    }
    for (std::size_t i = 0; i < 2; ++i)
      for (int q = 0; q < 2; ++q) {
        EXPECT_NEAR(out[0].particles.v[i][q], out[1].particles.v[i][q], 1e-12 * kSpeed);
        EXPECT_NEAR(out[0].particles.x[i][q], out[1].particles.x[i][q], 1e-12 * kRadius);
      }
  }
}

// The force of a contact whose line of centres turns, on a path prescribed exactly: two particles
// so heavy that their contact cannot bend their straight flight, passing at 0.8 of the touching
// distance (the normal turns by 74 degrees while they touch). The reference is the Caputo
// derivative of each component of zeta(t) = (R / |d| - 1) d, d = x_2 - x_1 (eq. 4), by Gauss-Legendre
// quadrature after the substitution w = (t - s)^(1 - a), which leaves a smooth integrand at a = 1/2.
struct Pass {
  double a, K, R;
  Vec3 d0, u;  // separation at t = 0, its rate
  double t_star;
  Vec3 zeta_rate(double s) const {
    const Vec3 d = d0 + u * s;
    const double n = norm(d);
    return u * (R / n - 1.0) - d * (R * dot(d, u) / (n * n * n));
  }
  Vec3 caputo(double t) const {  // D^a zeta at t
    static constexpr double x[10] = {0.9931285991850949, 0.9639719272779138, 0.9122344282513259, 0.8391169718222188,
                                     0.7463319064601508, 0.6360536807265150, 0.5108670019508271, 0.3737060887154195,
                                     0.2277858511416451, 0.0765265211334973};
    static constexpr double w[10] = {0.0176140071391521, 0.0406014298003869, 0.0626720483341091, 0.0832767415767048,
                                     0.1019301198172404, 0.1181945319615184, 0.1316886384491766, 0.1420961093183820,
                                     0.1491729864726037, 0.1527533871307258};
    const double p = 1.0 / (1.0 - a), W = std::pow(t - t_star, 1.0 - a);
    Vec3 sum;
    const int pieces = 8;  // composite 20-point rule: converged to round-off
    for (int q = 0; q < pieces; ++q) {
      const double lo = W * q / pieces, hi = W * (q + 1) / pieces, mid = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
      for (int k = 0; k < 10; ++k)
        for (const double sgn : {-1.0, 1.0}) {
          const double wq = mid + sgn * half * x[k];
          sum += zeta_rate(t - std::pow(wq, p)) * (w[k] * half);
        }
    }
    return sum * (p / std::tgamma(1.0 - a));
  }
};

// the largest error of the engine's contact force against the reference, relative to the largest force
double pass_error(double dt, fractional::Scheme scheme) {
  const double a = 0.5, R = 2 * kRadius, heavy = 1e20;
  LawSpec law;
  law.kind = laws::Kind::Fractional;
  law.alpha = a;
  law.stiffness = 1e3, law.damping = 0.05;
  law.history = scheme;
  law.overlap = Overlap::Vector;
  Spec s;
  s.dimension = 2, s.step = dt, s.contact = law;
  const double b = 0.8 * R, U = 0.5, x0 = std::sqrt(R * R - b * b) + U * 3.37e-6;
  s.particles.push_back({kRadius, heavy, "g", {-x0, -b, 0}, {U, 0, 0}, {}, std::nullopt});
  s.particles.push_back({kRadius, heavy, "g", {0, 0, 0}, {0, 0, 0}, {}, std::nullopt});
  const Compiled c = build(s);
  const Pass ref{a, std::pow(0.05, a) * std::pow(1e3, 1 - a), R, {x0, b, 0}, {-U, 0, 0}, 3.37e-6};
  State st = c.state;
  const double t_out = ref.t_star + 2 * std::sqrt(R * R - b * b) / U;
  double worst = 0, peak = 0;
  while (st.time < ref.t_star + 0.9 * (t_out - ref.t_star)) {  // the normal turns by some 66 degrees
    step(c.model, st);
    if (st.time <= ref.t_star + 2 * dt) continue;
    const Vec3 F = ref.caputo(st.time) * ref.K;
    const Vec3 f = st.particles.f[1];  // the force on the partner: K D^a zeta
    worst = std::max(worst, norm(f - F));
    peak = std::max(peak, norm(F));
  }
  // the outputs' contact force: its normal part along e and the rest as its tangential force
  const auto cf = contact_forces(c.model, st);
  EXPECT_EQ(cf.size(), 1u);
  const Vec3 d = st.particles.x[1] - st.particles.x[0], e = d * (1.0 / norm(d));
  EXPECT_LT(norm(e * cf[0].normal + cf[0].tangential - st.particles.f[1]), 1e-12 * norm(st.particles.f[1]));
  EXPECT_GT(norm(cf[0].tangential), 0.05 * norm(st.particles.f[1]));  // the contact has turned
  return worst / peak;
}

TEST(VectorOverlap, TurningContactMatchesTheCaputoDerivativeOfZeta) {
  // the L1 history's error goes as dt^(2 - a) = dt^1.5, the fast one's too (its kernel to 1e-9)
  for (const auto scheme : {fractional::Scheme::DirectL1, fractional::Scheme::Fast}) {
    const double e1 = pass_error(4e-6, scheme), e2 = pass_error(2e-6, scheme), e3 = pass_error(1e-6, scheme);
    const double order = std::log(e2 / e3) / std::log(2.0);
    std::printf("scheme %d: errors %.3e %.3e %.3e, order %.2f\n", static_cast<int>(scheme), e1, e2, e3, order);
    EXPECT_LT(e3, 1e-3);
    EXPECT_GT(order, 1.3);
    EXPECT_LT(e2, e1);
  }
}

TEST(VectorOverlap, ObliqueHitConvergesAndDiffersFromTheNormalForm) {
  // a = 0.5, impact parameter half the touching distance: the pair stays in contact for some 100
  // contact times while the line of centres turns by 35 degrees (50 under the normal form), then parts
  for (const auto integ : {IntegratorKind::Verlet, IntegratorKind::RK4}) {
    std::vector<Vec3> v;
    double turn = 0, turn_n = 0;
    for (const double dt : {4e-7, 2e-7, 1e-7})
      v.push_back(
          collide(build(oblique(fractional(0.5, Overlap::Vector), dt, 0.5, integ)), 3e-2, &turn).particles.v[1]);
    const double d1 = norm(v[0] - v[1]), d2 = norm(v[1] - v[2]);
    const double order = std::log(d1 / d2) / std::log(2.0);
    const State n = collide(build(oblique(fractional(0.5, Overlap::Normal), 1e-7, 0.5, integ)), 3e-2, &turn_n);
    const double apart = norm(n.particles.v[1] - v[2]) / kSpeed;
    std::printf(
        "integrator %d: |dv| %.3e %.3e, order %.2f; the line turns %.1f degrees (normal form %.1f); "
        "|v_normal - v_vector| / v0 = %.4f\n",
        static_cast<int>(integ), d1, d2, order, turn * 180 / std::numbers::pi, turn_n * 180 / std::numbers::pi, apart);
    EXPECT_GT(order, 1.3);  // the L1 history's dt^(2 - a)
    EXPECT_LT(d2, 1e-5 * kSpeed);
    EXPECT_GT(apart, 0.05);  // the forms differ once the contact turns (12 % here), far beyond the steps' error
    EXPECT_GT(turn, 0.5);
    EXPECT_GT(turn_n, turn);  // the vector form's contact ends earlier
  }
}

TEST(VectorOverlap, AngularMomentumOnlyWhereParticlesRotate) {
  const double dt = 2e-7;
  // without rotation the force off the normal is a net torque on the pair's orbit
  {
    const Compiled c = build(oblique(fractional(0.5, Overlap::Vector), dt, 0.5));
    const double L0 = angular_momentum(c.state), L1 = angular_momentum(collide(c));
    std::printf("no rotation: L changes by %.4f of L0\n", (L1 - L0) / L0);
    EXPECT_GT(std::abs(L1 - L0), 0.1 * std::abs(L0));  // (20 % here)
    const Compiled n = build(oblique(fractional(0.5, Overlap::Normal), dt, 0.5));
    EXPECT_NEAR(angular_momentum(collide(n)), L0, 1e-12 * std::abs(L0));  // the normal form is central
  }
  // with rotation it acts at the contact point: orbit and spins together keep it, with friction
  // beside it too (both sampled at the ends of a step where the contact begins or ends)
  for (const double mu : {0.0, 0.5})
    for (const auto integ : {IntegratorKind::Verlet, IntegratorKind::RK4}) {
      LawSpec law = fractional(0.5, Overlap::Vector);
      if (mu > 0) law.friction = mu;
      const Compiled c = build(oblique(law, dt, 0.5, integ, true));
      const double L0 = angular_momentum(c.state);
      State st = c.state;
      double worst = 0, spin = 0;
      while (st.time < 2e-3) {
        step(c.model, st);
        worst = std::max(worst, std::abs(angular_momentum(st) - L0));
        spin = std::max(spin, std::abs(st.particles.w[0].z / st.particles.inv_inertia[0]));
        if (st.contacts_ended > 0) break;
      }
      std::printf("rotation, friction %.1f, integrator %d: |L - L0| <= %.3e of L0, the spins carry %.3f of it\n", mu,
                  static_cast<int>(integ), worst / std::abs(L0), spin / std::abs(L0));
      EXPECT_GT(spin, 0.005 * std::abs(L0));  // the spins take up what the orbit gives (1.6 % here)
      EXPECT_LT(worst, 1e-12 * std::abs(L0));
    }
}

TEST(VectorOverlap, EnergyBalanceClosesAsTheStepShrinks) {
  // the work of the force's part off the normal, at the contact point, is in the balance: its
  // error falls at least as the step squared (Verlet's trapezoidal work)
  for (const bool rotate : {false, true}) {
    double err[2];
    int n = 0;
    for (const double dt : {4e-7, 1e-7}) {
      const Compiled c = build(oblique(fractional(0.5, Overlap::Vector), dt, 0.5, IntegratorKind::Verlet, rotate));
      const State st = collide(c);
      err[n] = std::abs(diagnostics(c.model, st).energy_error) / st.initial_kinetic;
      std::printf("rotate %d, dt %.0e: energy balance error %.3e of the kinetic energy\n", rotate, dt, err[n]);
      EXPECT_LT(err[n++], 1e-5);
    }
    EXPECT_GT(std::log(err[0] / err[1]) / std::log(4.0), 1.8);
  }
}

}  // namespace
}  // namespace fracdem
