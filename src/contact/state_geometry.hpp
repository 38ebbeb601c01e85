#pragma once
// A contact's geometry and friction's view of it, read from the State at given positions and
// velocities (for the passes that visit contacts one by one rather than row by row).
#include <algorithm>
#include <vector>

#include "contact/friction.hpp"
#include "contact/geometry.hpp"
#include "contact/workspace.hpp"
#include "fracdem/state.hpp"

namespace fracdem::contact {

/// Wall w's pose at time t (a servo wall's from the State's offset).
inline walls::Pose wall_pose(const Model& m, const State& st, std::size_t w, double t) {
  return walls::pose(m.walls[w], st.walls[w], st.time, t);
}

/// Wall contact k (j < 0) at positions x, rate velocities v, time t.
inline WallContact state_wall_contact(const Model& m, const State& st, const std::vector<Vec3>& x,
                                      const std::vector<Vec3>& v, double t, std::size_t k) {
  const std::int32_t i = st.contacts.i[k], w = wall_of(st.contacts.j[k]);
  return wall_contact(m.walls[w], wall_pose(m, st, w, t), st.particles.radius[i], x[i], v[i]);
}

/// The geometry of contact k at positions x, rate velocities v, time t.
inline Geometry state_geometry(const Model& m, const State& st, const Workspace& c, const std::vector<Vec3>& x,
                               const std::vector<Vec3>& v, double t, std::size_t k) {
  const Contacts& ct = st.contacts;
  const Particles& ps = st.particles;
  const std::int32_t i = ct.i[k], j = ct.j[k];
  if (j < 0) return state_wall_contact(m, st, x, v, t, k).g;
  if (c.box.sheared()) [[unlikely]] {
    const neighbor::Box box = c.box.at(t);
    return pair_geometry(ps.radius[i], ps.radius[j], box.separation(x[i], x[j]),
                         box.relative_velocity(x[i], x[j], v[j] - v[i]));
  }
  return pair_geometry(ps.radius[i], ps.radius[j], c.box.separation(x[i], x[j]), v[j] - v[i]);
}

inline double smaller_radius(const State& st, std::size_t k) {
  const auto& ct = st.contacts;
  const auto& r = st.particles.radius;
  return ct.j[k] >= 0 ? std::min(r[ct.i[k]], r[ct.j[k]]) : r[ct.i[k]];
}

/// Friction's view of contact k in geometry g at positions x, velocities v, angular velocities w
/// (null: none), time t.
inline Partners state_partners(const Model& m, const State& st, const Workspace& c, const std::vector<Vec3>& x,
                               const std::vector<Vec3>& v, const std::vector<Vec3>* w, double t, std::size_t k,
                               const Geometry& g) {
  const Contacts& ct = st.contacts;
  const Particles& ps = st.particles;
  const std::int32_t i = ct.i[k], j = ct.j[k];
  const Vec3 wi = w ? (*w)[i] : Vec3{};
  if (j < 0) return wall_partners(state_wall_contact(m, st, x, v, t, k), ps.radius[i], v[i], wi);
  return pair_partners(ps.radius[i], ps.radius[j], g.overlap, c.box.relative_velocity(x[i], x[j], v[j] - v[i]), wi,
                       w ? (*w)[j] : Vec3{});
}

}  // namespace fracdem::contact
