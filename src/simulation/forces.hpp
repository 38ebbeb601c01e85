#pragma once
// Forces that do not need the step's bookkeeping: external forces, contact geometry, and one
// contact's force from its law.
#include <tuple>
#include <vector>

#include "fracdem/model.hpp"
#include "fracdem/state.hpp"

namespace fracdem::detail {

/// f = gravity and body forces at time t (assigned, not added).
void external_forces(const Model& m, double t, const std::vector<Vec3>& x, const std::vector<Vec3>& v,
                     std::vector<Vec3>& f);

/// Pairs overlapping at positions x, as (i, j, overlap).
std::vector<std::tuple<std::int32_t, std::int32_t, double>> initial_overlaps(const Model& m,
                                                                             const std::vector<Vec3>& x);

/// The geometry of one contact: overlap (eq. 2), its rate, and the unit normal e from particle i
/// towards its partner (eq. 3; for a wall, minus the wall's normal). The force on i is -P e.
struct Geometry {
  double overlap = 0.0;  // m
  double rate = 0.0;     // d(overlap)/dt, m/s
  Vec3 e;                // unit
};
/// rel = x_partner - x_i (minimum image), relv = v_partner - v_i; for walls the partner is the
/// plane's nearest point and its velocity.
Geometry pair_geometry(double ri, double rj, const Vec3& rel, const Vec3& relv);
Geometry wall_geometry(const Wall& w, double t, double ri, const Vec3& x, const Vec3& v);

/// The law's force P for a trial state `g` at a time `h` after the contact's newest committed
/// history sample (fractional), given the law's state, whether or not the contact is released.
double law_force(const Model& m, const ContactTable& table, const Contact& c, const Geometry& g, double h);
/// law_force(), or 0 for a released contact.
double contact_force(const Model& m, const ContactTable& table, const Contact& c, const Geometry& g, double h);

/// m_eff of contact partners (a wall has infinite mass).
inline double effective_mass(const Model& m, std::int32_t i, std::int32_t j) {
  if (j < 0) return m.mass[i];
  return m.mass[i] * m.mass[j] / (m.mass[i] + m.mass[j]);
}

}  // namespace fracdem::detail
