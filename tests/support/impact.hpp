#pragma once
// One particle hitting a wall (or two particles head-on) under the fractional law, against the
// exact solution of docs/model.md, "The exact solution":
//   delta(tau) = v0 tau E_{2-a,2}(-lambda tau^(2-a)),  delta'(tau) = v0 E_{2-a,1}(-lambda tau^(2-a)).
#include <cmath>
#include <numbers>
#include <optional>

#include "fracdem/simulation.hpp"
#include "fractional/mittag_leffler.hpp"

namespace fracdem::testing {

/// The paper's Fig. 2 grains and impact: mass, radius, approach speed, and the contact time and
/// restitution from which the spring-dashpot's k and c follow.
constexpr double kMass = 1.35e-5, kRadius = 1.4e-3, kSpeed = 0.21, kTc = 1e-4, kE = 0.9;
inline double stiffness() {
  const double le = std::log(kE), pi = std::numbers::pi;
  return kMass * (pi * pi + le * le) / (kTc * kTc);
}
inline double damping() { return -2.0 * kMass * std::log(kE) / kTc; }

/// A one-dimensional binary contact: one particle (radius r, mass m) moving at v0 onto a plate
/// at x = 0, or (`pair`) two of them approaching at v0/2 each (m_eff = m/2). The contact begins
/// `phase` of a step into the 11th step, so that t* = 10 + phase steps, inside a step.
inline Spec binary_contact(const LawSpec& law, double dt, bool pair, IntegratorKind integ, double r, double m,
                           double v0, double phase = 0.37) {
  Spec s;
  s.dimension = 1;
  s.step = dt;
  s.integrator = integ;
  s.contact = law;
  const double gap = v0 * dt * (10.0 + phase);
  if (pair) {
    s.particles.push_back({r, m, "grain", {0, 0, 0}, {0.5 * v0, 0, 0}, {}, std::nullopt});
    s.particles.push_back({r, m, "grain", {2 * r + gap, 0, 0}, {-0.5 * v0, 0, 0}, {}, std::nullopt});
  } else {
    s.walls.push_back({"plate", {0, 0, 0}, {1, 0, 0}, std::nullopt});
    s.particles.push_back({r, m, "grain", {r + gap, 0, 0}, {-v0, 0, 0}, {}, std::nullopt});
  }
  return s;
}

struct ExactImpact {
  double a, lambda, v0;
  double overlap(double tau) const {
    if (tau <= 0.0) return 0.0;
    return v0 * tau * fractional::mittag_leffler(2.0 - a, 2.0, -lambda * std::pow(tau, 2.0 - a));
  }
  double rate(double tau) const {
    if (tau <= 0.0) return v0;
    return v0 * fractional::mittag_leffler(2.0 - a, 1.0, -lambda * std::pow(tau, 2.0 - a));
  }
  /// First positive zero of the overlap (its end), or nullopt if none before `limit`.
  std::optional<double> duration(double limit) const {
    // scan for the sign change after the peak, then bisect
    const double scale = std::pow(lambda, -1.0 / (2.0 - a));
    double lo = 0.5 * scale, step = 0.05 * scale;
    while (lo < limit && overlap(lo + step) > 0.0) lo += step;
    if (lo >= limit) return std::nullopt;
    double hi = lo + step;
    for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) (overlap(0.5 * (lo + hi)) > 0.0 ? lo : hi) = 0.5 * (lo + hi);
    return 0.5 * (lo + hi);
  }
  double restitution(double duration) const { return -rate(duration) / v0; }
};

}  // namespace fracdem::testing
