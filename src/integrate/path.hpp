#pragma once
// Every particle's motion inside a step, s = t - t0 in [0, dt], as the integrator defines it: the
// path on which contact events are located and event forces integrated (contact/events.hpp).
#include <vector>

#include "fracdem/vec.hpp"

namespace fracdem::integrate {

/// One particle's motion, or a pair's relative motion (x_j - x_i), as a polynomial in s:
/// position a + s (b + s (c + s d)), velocity b + s (2 c + 3 s d). Formed once per event, so that
/// locating it and integrating its force cost a few multiply-adds per point.
struct Motion {
  Vec3 a, b, c, d;
  Vec3 position(double s) const { return a + (b + (c + d * s) * s) * s; }
  Vec3 velocity(double s) const { return b + (c * 2.0 + d * (3.0 * s)) * s; }
};

/// Velocity Verlet's own path: x0 + s v0 + s^2/2 a0, a0 = f0 / m.
struct QuadraticPath {
  const std::vector<Vec3>& x0_;
  const std::vector<Vec3>& v0;
  const std::vector<Vec3>& f0;
  const std::vector<double>& inv_mass;
  const std::vector<Vec3>& x0() const { return x0_; }
  Vec3 displacement(std::size_t i, double s) const { return v0[i] * s + (f0[i] * inv_mass[i]) * (0.5 * s * s); }
  Vec3 velocity(std::size_t i, double s) const { return v0[i] + (f0[i] * inv_mass[i]) * s; }
  /// particle i's motion from x0 (a = x0_i), or j's relative to i's (a = the minimum image sep)
  Motion single(std::size_t i) const { return {x0_[i], v0[i], (f0[i] * inv_mass[i]) * 0.5, Vec3{}}; }
  Motion relative(std::size_t i, std::size_t j, const Vec3& sep) const {
    return {sep, v0[j] - v0[i], (f0[j] * inv_mass[j] - f0[i] * inv_mass[i]) * 0.5, Vec3{}};
  }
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
  // the cubic through (0, x0, v0) and (dt, x1, v1): x0 + s v0 + s^2 (3 D / dt^2 - (2 v0 + v1) / dt)
  // + s^3 ((v0 + v1) / dt^2 - 2 D / dt^3), D = x1 - x0
  static Motion cubic(const Vec3& x0, const Vec3& D, const Vec3& v0, const Vec3& v1, double dt) {
    const double h = 1.0 / dt;
    return {x0, v0, (D * (3.0 * h) - v0 * 2.0 - v1) * h, ((v0 + v1) - D * (2.0 * h)) * (h * h)};
  }
  Motion single(std::size_t i) const { return cubic(x0_[i], x1[i] - x0_[i], v0[i], v1[i], dt); }
  Motion relative(std::size_t i, std::size_t j, const Vec3& sep) const {
    return cubic(sep, (x1[j] - x0_[j]) - (x1[i] - x0_[i]), v0[j] - v0[i], v1[j] - v1[i], dt);
  }
};

}  // namespace fracdem::integrate
