#pragma once
// Every particle's motion inside a step, s = t - t0 in [0, dt], as the integrator defines it: the
// path on which contact events are located and event forces integrated (contact/events.hpp).
#include <vector>

#include "fracdem/vec.hpp"

namespace fracdem::integrate {

/// Velocity Verlet's own path: x0 + s v0 + s^2/2 a0, a0 = f0 / m.
struct QuadraticPath {
  const std::vector<Vec3>& x0_;
  const std::vector<Vec3>& v0;
  const std::vector<Vec3>& f0;
  const std::vector<double>& inv_mass;
  const std::vector<Vec3>& x0() const { return x0_; }
  Vec3 displacement(std::size_t i, double s) const { return v0[i] * s + (f0[i] * inv_mass[i]) * (0.5 * s * s); }
  Vec3 velocity(std::size_t i, double s) const { return v0[i] + (f0[i] * inv_mass[i]) * s; }
};

/// The cubic Hermite interpolant of (x0, v0) and (x1, v1) (RK4).
struct HermitePath {
  double dt;
  const std::vector<Vec3>& x0_;
  const std::vector<Vec3>& v0;
  const std::vector<Vec3>& x1;
  const std::vector<Vec3>& v1;
  const std::vector<Vec3>& x0() const { return x0_; }
  Vec3 displacement(std::size_t i, double s) const {
    const double t = s / dt, t2 = t * t, t3 = t2 * t;
    const double h10 = t3 - 2.0 * t2 + t, h01 = -2.0 * t3 + 3.0 * t2, h11 = t3 - t2;
    return v0[i] * (h10 * dt) + (x1[i] - x0_[i]) * h01 + v1[i] * (h11 * dt);
  }
  Vec3 velocity(std::size_t i, double s) const {
    const double t = s / dt, t2 = t * t;
    const double d10 = 3.0 * t2 - 4.0 * t + 1.0, d01 = (-6.0 * t2 + 6.0 * t) / dt, d11 = 3.0 * t2 - 2.0 * t;
    return v0[i] * d10 + (x1[i] - x0_[i]) * d01 + v1[i] * d11;
  }
};

}  // namespace fracdem::integrate
