#pragma once
// Hard spheres: when two of them (or one and a wall) meet in free flight, and what an instantaneous
// collision of restitution e does to their velocities (docs/model.md, section "Event-driven
// reference"). Pure functions of plain numbers, so that each is tested against a hand solution.
#include <cmath>
#include <limits>

#include "fracdem/vec.hpp"

namespace fracdem::eventdriven {

inline constexpr double kNever = std::numeric_limits<double>::infinity();

/// The earliest s >= 0 at which two spheres touch while approaching: d = x_j - x_i, u = v_j - v_i
/// (constant between collisions, gravity included: it moves both alike), sigma = r_i + r_j. A pair
/// touching or overlapping and approaching meets now (0); a receding one never.
inline double pair_time(const Vec3& d, const Vec3& u, double sigma) {
  const double b = dot(d, u);
  if (b >= 0.0) return kNever;
  const double c = dot(d, d) - sigma * sigma;
  if (c <= 0.0) return 0.0;
  const double disc = b * b - dot(u, u) * c;
  if (disc < 0.0) return kNever;
  return c / (-b + std::sqrt(disc));  // the smaller root of |d + u s| = sigma, without cancellation
}

/// The earliest s >= 0 at which a sphere meets a fixed plane while approaching it: h is the gap
/// (centre to plane along the normal, minus the radius), un the velocity along the normal (into the
/// domain positive), gn the acceleration along it; the gap is h + un s + gn s^2 / 2.
inline double wall_time(double h, double un, double gn) {
  if (h <= 0.0) {
    if (un < 0.0) return 0.0;
    if (!(gn < 0.0)) return kNever;
    return (un + std::sqrt(un * un - 2.0 * gn * h)) / -gn;  // leaves the plane and falls back
  }
  if (un < 0.0) {
    const double disc = un * un - 2.0 * gn * h;
    return disc < 0.0 ? kNever : 2.0 * h / (-un + std::sqrt(disc));  // the first root, without cancellation
  }
  if (!(gn < 0.0)) return kNever;
  return (un + std::sqrt(un * un - 2.0 * gn * h)) / -gn;
}

/// Velocities after a collision of restitution e along the unit normal n (from i to j): the normal
/// part of v_j - v_i becomes -e times itself, momentum is kept. Returns the energy dissipated,
/// (1 - e^2) m_eff u_n^2 / 2 (J); nothing happens for a pair that is not approaching.
inline double collide(Vec3& vi, Vec3& vj, double mi, double mj, const Vec3& n, double e) {
  const double un = dot(vj - vi, n);
  if (!(un < 0.0)) return 0.0;
  const double q = (1.0 + e) * un / (mi + mj);
  vi += n * (q * mj);
  vj -= n * (q * mi);
  return 0.5 * (1.0 - e * e) * (mi * mj / (mi + mj)) * un * un;
}

/// The same against a fixed wall of unit normal n (into the domain): the particle's normal velocity
/// becomes -e times itself. Returns the energy dissipated.
inline double collide_wall(Vec3& v, double m, const Vec3& n, double e) {
  const double un = dot(v, n);
  if (!(un < 0.0)) return 0.0;
  v -= n * ((1.0 + e) * un);
  return 0.5 * (1.0 - e * e) * m * un * un;
}

}  // namespace fracdem::eventdriven
