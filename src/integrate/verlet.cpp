// Velocity Verlet (kick-drift-kick) with one force evaluation per step, as in LAMMPS and
// LIGGGHTS: rate-dependent forces see the half-step velocity. Its path inside a step is
// x0 + s v0 + s^2/2 a0, on which events are located exactly. Contacts that go on through the step
// cost what they cost in LAMMPS (one fused pass); only event contacts are located, integrated by
// quadrature and corrected (docs/model.md, "Impulses of contacts that act over part of a step").
#include "contact/events.hpp"
#include "contact/pass.hpp"
#include "integrate/integrators.hpp"
#include "integrate/path.hpp"

namespace fracdem::integrate {
namespace {

using contact::Geometry;

// The contact's force vector at t0 as the previous step gathered it (P0 e0), zero if not touching.
Vec3 start_force(const Model& m, const State& st, const detail::Cache& c, const detail::Event& e, double t0) {
  if (!e.active0) return Vec3{};
  const auto& P = st.particles;
  return contact::state_geometry(m, st, c, P.x, P.v, t0, e.k).e * st.contacts.force(e.k);
}

template <class L, bool Rot>
void step(const Model& m, State& st, detail::Cache& c) {
  Particles& P = st.particles;
  const std::size_t n = P.size();
  const double dt = m.dt, t0 = st.time, t1 = t0 + dt;
  const double t_next = m.start_time + static_cast<double>(st.step + 1) * dt;  // the State's next time
  contact::prepare(m, st, c);
  c.x1.resize(n), c.v1.resize(n);
  // a damping force sees the velocity predicted at the step's end, v0 + dt a0 (second order; the
  // half step's velocity, as LAMMPS uses, makes it first order), the springs grow at the half
  // step's (the midpoint rule)
  const bool damped = m.damped;
  if (damped) c.vp.resize(n);
  const std::vector<Vec3>& vr = damped ? c.vp : c.v1;
  if constexpr (Rot) c.w1.resize(n), c.t1.resize(n);

  // kick and drift (c.v1 holds the half-step velocity until the closing kick); has any particle
  // moved more than skin / 2 since the list was built?
  const double limit = 0.25 * c.list.skin * c.list.skin;
  const std::size_t nb = contact::block_count(n);
  if (c.blocks.size() < nb) c.blocks.resize(nb);
  core::parallel_for_blocks(nb, m.threads, [&](std::size_t b) {
    detail::Block& out = c.blocks[b];
    out.moved = false;
    double reach2 = 0.0;
    for (std::size_t i = b * contact::kRowsPerBlock; i < std::min(n, (b + 1) * contact::kRowsPerBlock); ++i) {
      const Vec3 a0 = P.f[i] * P.inv_mass[i];
      c.v1[i] = P.v[i] + a0 * (0.5 * dt);
      c.x1[i] = P.x[i] + c.v1[i] * dt;
      if (damped) c.vp[i] = P.v[i] + a0 * dt;
      if constexpr (Rot) c.w1[i] = P.w[i] + P.torque[i] * (0.5 * dt * P.inv_inertia[i]);
      const Vec3 d = c.box.separation(c.list.x_ref[i], c.x1[i]);
      out.moved = out.moved || !(dot(d, d) <= limit);  // a non-finite position counts as moved
      reach2 = std::max(reach2, dot(c.v1[i], c.v1[i]));
    }
    out.reach = std::sqrt(reach2) * dt;
  });
  bool moved = m.neighbor == NeighborKind::LinkedCells;
  double reach = 0.0;
  for (std::size_t b = 0; b < nb; ++b) moved = moved || c.blocks[b].moved, reach = std::max(reach, c.blocks[b].reach);
  // (a model compiled without particles has no skin to judge by: then the list is rebuilt every step)
  if (m.skin > 0.0 && !(reach <= 0.5 * m.skin)) contact::fail_travel(m, st, c, c.x1, c.v1, t1);
  if (moved) {
    if (const auto i = contact::first_nonfinite(c.x1, c.v1); i >= 0) contact::fail_nonfinite(m, st, c, i, t1);
    contact::rebuild(m, st, c, c.x1);
  } else if (st.step % 32 == 0) {
    contact::renumber(m, st, c);
  }

  // the fused pass, then the new contacts
  contact::classify<L, Rot>(m, st, c, c.x1, vr, t0, true, &c.v1, reach, &c.v1);
  contact::merge_blocks(m, st, c, t0);
  for (std::size_t b = 0; b < nb; ++b)
    if (c.blocks[b].unstable >= 0)
      contact::fail_overlap(m, st, c, c.blocks[b].unstable, c.blocks[b].unstable_overlap, t1);

  // events on Verlet's own path
  const QuadraticPath path{P.x, P.v, P.f, P.inv_mass};
  contact::resolve_events<L>(m, st, c, c.events, path, t0);
  // positions: Verlet moved by dt^2/2 P0 e0 for a contact touching at t0; the event gives its
  // moment instead (a no-tension release changes velocities only: positions stand)
  for (const auto& e : c.events) {
    if (e.kind == detail::Event::Tension) continue;
    contact::push(st, c.x1, e.k, e.moment - start_force(m, st, c, e, t0) * (0.5 * dt * dt));
  }
  contact::refresh<L, Rot>(m, st, c, c.x1, vr, t0, true, &c.v1);
  double over = 0.0;
  if (const auto k = contact::refreshed_unstable(m, st, c, over); k >= 0) contact::fail_overlap(m, st, c, k, over, t1);

  // velocities: Verlet gives dt/2 (P0 e0 + P1 e1) to an event contact, the event its impulse instead
  double work = 0.0, wall_work = 0.0;
  for (std::size_t b = 0; b < nb; ++b) work += c.blocks[b].work, wall_work += c.blocks[b].wall_work;
  for (const auto& e : c.events) {
    contact::push(st, c.v1, e.k, e.impulse - (start_force(m, st, c, e, t0) + c.F[e.k]) * (0.5 * dt));
    work += e.work, wall_work += e.wall_work;
  }
  contact::resum_own(m, st, c);

  // one pass: forces at the step's end (external, own contacts, the partners' contacts below),
  // the closing kick, the external forces' power, finiteness, the wrap into the box
  const contact::External ext0(m, st, t0, c.fe0), ext1(m, st, t_next, c.fe1);
  const bool external = !(m.gravity == Vec3{}) || !m.body_forces.empty();
  const auto& list = c.list;
  core::parallel_for_blocks(nb, m.threads, [&](std::size_t b) {
    detail::Block& out = c.blocks[b];
    double power = 0.0;
    bool finite = true;
    for (std::size_t i = b * contact::kRowsPerBlock; i < std::min(n, (b + 1) * contact::kRowsPerBlock); ++i) {
      const Vec3 fe = external ? ext1.at(i, P.mass[i]) : Vec3{};
      Vec3 f = fe + c.own[i];
      Vec3 tq;
      if constexpr (Rot) tq = c.own_t[i];
      for (std::int32_t s = list.row_begin(i); s < list.row_upper(i); ++s)
        if (const std::int32_t k = list.contact[s]; k >= 0) {
          f += c.F[k];
          if constexpr (Rot) f += c.tangent[k].F, tq += c.tangent[k].Tj;
        }
      c.own[i] = f;  // the pass's own sums become the forces at the step's end
      const Vec3 v = c.v1[i] + f * (0.5 * dt * P.inv_mass[i]);
      c.v1[i] = v;
      if constexpr (Rot) {
        const Vec3 w = c.w1[i] + tq * (0.5 * dt * P.inv_inertia[i]);
        c.w1[i] = w, c.t1[i] = tq;
        finite = finite && std::isfinite(w.x + w.y + w.z);
      }
      if (external) power += dot(ext0.at(i, P.mass[i]), P.v[i]) + dot(fe, v);
      const Vec3& x = c.x1[i];
      finite = finite && std::isfinite(x.x + x.y + x.z + v.x + v.y + v.z);
      c.x1[i] = c.box.wrap(x);
    }
    out.work = power;  // the classify sums are taken: reuse the field for the power
    out.nonfinite = !finite;
  });
  double ext = 0.0;
  for (std::size_t b = 0; b < nb; ++b) {
    if (c.blocks[b].nonfinite) {
      std::int32_t i = static_cast<std::int32_t>(b * contact::kRowsPerBlock);
      const auto ok = [&](std::int32_t q) {
        const bool w = !Rot || std::isfinite(c.w1[q].x + c.w1[q].y + c.w1[q].z);
        return w && std::isfinite(c.v1[q].x + c.v1[q].y + c.v1[q].z) &&
               std::isfinite(c.x1[q].x + c.x1[q].y + c.x1[q].z);
      };
      while (ok(i)) ++i;
      contact::fail_nonfinite(m, st, c, i, t1);
    }
    ext += c.blocks[b].work;
  }

  // nothing can fail any more
  st.contact_work += work;
  st.external_work += 0.5 * dt * ext + wall_work;
  c.f1.swap(c.own);  // commit takes the forces from c.f1 and gives it the old ones: own's storage next step
  contact::commit(m, st, c);
  c.own.swap(c.f1);
}

}  // namespace

void verlet_step(const Model& m, State& st, detail::Cache& c) {
  contact::with_law(m, [&]<class L>() {
    if (m.rotation)
      step<L, true>(m, st, c);
    else
      step<L, false>(m, st, c);
  });
}

}  // namespace fracdem::integrate
