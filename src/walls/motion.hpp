#pragma once
// A wall's rigid motion at a time: where it has moved from where the scenario placed it (its
// translation, and its rotation about its axis), and the velocity of its surface at a point
// (docs/model.md, "Walls"). Shapes are evaluated in the wall's own frame: a point goes there
// by to_wall and the normal comes back by to_world.
#include <cmath>

#include "fracdem/walls.hpp"

namespace fracdem::walls {

struct Pose {
  Vec3 shift;     // the translation, m
  Vec3 velocity;  // its rate, m/s
  bool turned = false;
  Vec3 centre;  // a point of the rotation axis where the scenario placed it
  Vec3 omega;   // angular velocity, rad/s
  double R[3][3] = {{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}};  // the rotation (wall frame to world)

  [[gnu::always_inline]] Vec3 to_wall(const Vec3& x) const {
    if (!turned) return x - shift;
    const Vec3 y = x - shift - centre;
    return Vec3{R[0][0] * y.x + R[1][0] * y.y + R[2][0] * y.z, R[0][1] * y.x + R[1][1] * y.y + R[2][1] * y.z,
                R[0][2] * y.x + R[1][2] * y.y + R[2][2] * y.z} +
           centre;
  }
  Vec3 to_world(const Vec3& d) const {  // a direction
    if (!turned) return d;
    return {R[0][0] * d.x + R[0][1] * d.y + R[0][2] * d.z, R[1][0] * d.x + R[1][1] * d.y + R[1][2] * d.z,
            R[2][0] * d.x + R[2][1] * d.y + R[2][2] * d.z};
  }
  Vec3 point_to_world(const Vec3& xw) const { return turned ? to_world(xw - centre) + centre + shift : xw + shift; }
  /// The velocity of the wall's material point at world position p, m/s.
  Vec3 surface_velocity(const Vec3& p) const { return turned ? velocity + cross(omega, p - centre - shift) : velocity; }
};

/// Wall w at time t; `s` its run state (a servo wall's offset at the State's time t_state).
inline Pose pose(const Wall& w, const WallState& s, double t_state, double t) {
  Pose p;
  if (w.servo) {
    p.velocity = s.velocity;
    p.shift = s.offset + s.velocity * (t - t_state);
  } else if (!w.velocities.empty() || w.amplitude > 0.0) {
    p.shift = w.offset(t);
    p.velocity = w.velocity(t);
  }
  if (w.rotates) {
    p.turned = true;
    p.centre = w.axis_point;
    p.omega = w.spin_axis * w.rate;
    const double a = w.rate * (t - w.start_time), c = std::cos(a), sn = std::sin(a), C = 1.0 - c;
    const Vec3& k = w.spin_axis;  // Rodrigues' formula
    p.R[0][0] = c + k.x * k.x * C, p.R[0][1] = k.x * k.y * C - k.z * sn, p.R[0][2] = k.x * k.z * C + k.y * sn;
    p.R[1][0] = k.y * k.x * C + k.z * sn, p.R[1][1] = c + k.y * k.y * C, p.R[1][2] = k.y * k.z * C - k.x * sn;
    p.R[2][0] = k.z * k.x * C - k.y * sn, p.R[2][1] = k.z * k.y * C + k.x * sn, p.R[2][2] = c + k.z * k.z * C;
  }
  return p;
}

/// The wall's reference point (its point, centre, axis point or apex) at pose p.
inline Vec3 reference(const Wall& w, const Pose& p) { return p.point_to_world(w.point); }

}  // namespace fracdem::walls
