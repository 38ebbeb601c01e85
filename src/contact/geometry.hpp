#pragma once
// The geometry of one contact: overlap (the paper's eq. 2), its rate, and the unit normal e from particle i
// towards its partner (the paper's eq. 3; for a wall, minus the wall's normal). The force on i is -P e, on the
// partner +P e.
#include "fracdem/model.hpp"
#include "walls/motion.hpp"
#include "walls/shape.hpp"

namespace fracdem::contact {

struct Geometry {
  double overlap = 0.0;  // m
  double rate = 0.0;     // d(overlap)/dt, m/s
  Vec3 e;                // unit
};

/// rel = x_partner - x_i (minimum image), relv = v_partner - v_i.
inline Geometry pair_geometry(double ri, double rj, const Vec3& rel, const Vec3& relv) {
  Geometry g;
  const double d = norm(rel);
  g.e = d > 0.0 ? rel * (1.0 / d) : Vec3{1.0, 0.0, 0.0};
  g.overlap = ri + rj - d;
  g.rate = -dot(relv, g.e);
  return g;
}

/// A contact with a wall: its geometry, the contact point on the wall's surface and the wall's
/// velocity there (what friction and the wall's work see).
struct WallContact {
  Geometry g;
  Vec3 point;  // m
  Vec3 vw;     // m/s
  Vec3 omega;  // the wall's angular velocity, rad/s
};

/// A particle of radius ri at x moving at v against wall w at pose p (docs/model.md, "Walls": the
/// rate is the particle's velocity relative to the surface at the contact point, along e).
inline WallContact wall_contact(const Wall& w, const walls::Pose& p, double ri, const Vec3& x, const Vec3& v) {
  const walls::Surface s = walls::nearest(w, p.to_wall(x));
  WallContact c;
  c.g.e = -p.to_world(s.normal);
  c.g.overlap = ri - s.gap;
  c.point = x + c.g.e * s.gap;
  c.vw = p.surface_velocity(c.point);
  c.omega = p.omega;
  c.g.rate = dot(v - c.vw, c.g.e);
  return c;
}

/// The overlap of particle radius ri at x with wall w at pose p (no rate, no normal). Asked of
/// every particle and wall every step: in line, with the shape's dispatch.
[[gnu::always_inline]] inline double wall_overlap(const Wall& w, const walls::Pose& p, double ri, const Vec3& x) {
  return ri - walls::nearest(w, p.to_wall(x)).gap;
}

/// The power of force f on the particle at the wall's velocity at the contact point (the wall's
/// work on the particles, docs/model.md, "Energy").
inline double wall_power(const WallContact& c, const Vec3& f) { return dot(f, c.vw); }

/// m_eff of contact partners (inverse masses; a wall has infinite mass: inv_j = 0).
inline double effective_mass(double inv_i, double inv_j) { return 1.0 / (inv_i + inv_j); }
/// R_eff of a pair (a wall, of infinite radius, leaves r_i).
inline double effective_radius(double ri, double rj) { return ri * rj / (ri + rj); }

}  // namespace fracdem::contact
