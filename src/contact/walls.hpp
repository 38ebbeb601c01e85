#pragma once
// What the contact passes need of moving walls: their poses over the step, and the work a moving
// wall does on the particles through its contacts (docs/model.md, "Energy": the power of the
// contact's force on the particle at the wall's velocity at the contact point).
#include "contact/friction.hpp"
#include "contact/geometry.hpp"
#include "contact/scratch.hpp"
#include "fracdem/state.hpp"

namespace fracdem::contact {

/// Every wall's pose at the step's start t0 and end (into sc.poses0, sc.poses1).
inline void wall_poses(const Model& m, const State& st, double t0, Scratch& sc) {
  const std::size_t nw = m.walls.size();
  sc.poses0.resize(nw), sc.poses1.resize(nw);
  for (std::size_t w = 0; w < nw; ++w) {
    sc.poses0[w] = walls::pose(m.walls[w], st.walls[w], st.time, t0);
    sc.poses1[w] = walls::pose(m.walls[w], st.walls[w], st.time, t0 + m.dt);
  }
}

/// The trapezoid over the step of a moving wall's work through the force of contact k off its
/// normal (friction, `t` where particles rotate; the vector overlap's part off the normal, F the
/// contact's force vector at the step's end): w0 and w1 the contact at the step's ends. Zero
/// unless the contact acts on at the step's end (an event's is the event's).
inline double moving_wall_tangential(const Model& m, const Contacts& ct, std::size_t k, int q, const WallContact& w0,
                                     const WallContact& w1, double dt, const detail::Tangent* t, const Vec3& F) {
  const ContactRecord& r = ct.rec[k];
  if (!(r.status == ContactStatus::Touching && w1.g.overlap > 0.0 && !(r.force[q] <= 0.0 && r.no_tension))) return 0.0;
  Vec3 f0, f1;           // on the wall
  double rolling = 0.0;  // a turning wall's power through the rolling torque M on the particle, M.w_wall
  if (t) {
    f0 += at3(friction_half(m, ct, k, ct.parity) + laws::friction::kFt), f1 += t->F;
    if (m.friction_half == laws::friction::kRollingHalf)
      rolling = dot(at3(friction_half(m, ct, k, ct.parity) + laws::friction::kMr), w0.omega) +
                dot(at3(friction_half(m, ct, k, q) + laws::friction::kMr), w1.omega);
  }
  if (m.vector_offset >= 0) f0 += committed_off_normal(m, ct, k), f1 += F - w1.g.e * r.force[q];
  return 0.5 * dt * (rolling - wall_power(w0, f0) - wall_power(w1, f1));
}

}  // namespace fracdem::contact
