// Velocity Verlet (kick-drift-kick) with one force evaluation per step, as in LAMMPS and
// LIGGGHTS: rate-dependent forces see the half-step velocity. Its path inside a step is
// x0 + s v0 + s^2/2 a0, on which events are located exactly. Contacts that go on through the step
// cost what they cost in LAMMPS (one fused pass); only event contacts are located, integrated by
// quadrature and corrected (docs/model.md, "Impulses of contacts that act over part of a step").
#include "integrate/verlet.hpp"

#include "contact/pass.hpp"
#include "external/forces.hpp"
#include "integrate/path.hpp"

namespace fracdem::integrate {
namespace {

// Steps between renumberings of the contacts (besides every rebuild, and whenever new contacts
// found no room near their place: contact::scattered). A new contact takes a free slot just
// before the one the passes visit before it (contact::Table::take), so the slab stays nearly in
// their order; renumbering restores it exactly. Every 32 steps rather than every 8 with new
// contacts anywhere: the gas at N = 97 336 over 1500 steps 1.03x to 1.07x on one thread, 1.07x to
// 1.10x on two (docs/performance.md).
constexpr std::int64_t kRenumberEvery = 32;

using contact::Geometry;

// The contact's normal force vector at t0 as the previous step gathered it (P0 e0), zero if not
// touching (the vector overlap's part off the normal stays sampled at the step's ends).
Vec3 start_force(const Model& m, const State& st, const contact::Workspace& c, const detail::Event& e, double t0) {
  if (!e.active0) return Vec3{};
  const auto& ps = st.particles;
  return contact::state_geometry(m, st, c, ps.x, ps.v, t0, e.k).e * st.contacts.force(e.k);
}

// kick and drift (end.v1 holds the half-step velocity until the closing kick); whether any
// particle moved more than skin / 2 since the list was built. Returns the largest displacement.
template <bool Rot>
double kick_drift(const Model& m, State& st, contact::Workspace& c, VerletScratch& s, bool& moved) {
  const Particles& ps = st.particles;
  const std::size_t n = ps.size();
  const double dt = m.dt;
  const bool damped = m.damped;
  contact::StepEnd& end = c.end;
  const double limit = c.list.stale2(c.box);
  const std::size_t nb = contact::block_count(n);
  if (s.kicks.size() < nb) s.kicks.resize(nb);
  // (the arrays by their data, in registers through the loop)
  Vec3 *v1 = end.v1.data(), *x1 = end.x1.data(), *vp = s.predicted.data(), *w1 = end.w1.data();
  const Vec3 *f0 = ps.f.data(), *v0 = ps.v.data(), *x0 = ps.x.data(), *ref = c.list.x_ref.data();
  const double* inv_mass = ps.inv_mass.data();
  const neighbor::Box& box = c.box;
  core::parallel_for_blocks(nb, m.threads, [&](std::size_t b) {
    // (local copies: the stores below cannot make the compiler read them again)
    const neighbor::Box box_here = box;
    const double dt_here = dt, limit_here = limit;
    const bool damped_here = damped;
    bool moved_here = false;
    double reach2 = 0.0;
    for (std::size_t i = b * contact::kRowsPerBlock, last = std::min(n, (b + 1) * contact::kRowsPerBlock); i < last;
         ++i) {
      const Vec3 a0 = f0[i] * inv_mass[i];
      const Vec3 v = v0[i] + a0 * (0.5 * dt_here);
      const Vec3 x = x0[i] + v * dt_here;
      v1[i] = v;
      x1[i] = x;
      if (damped_here) vp[i] = v0[i] + a0 * dt_here;
      if constexpr (Rot) w1[i] = ps.w[i] + ps.torque[i] * (0.5 * dt_here * ps.inv_inertia[i]);
      const Vec3 d = box_here.separation(ref[i], x);
      moved_here = moved_here || !(dot(d, d) <= limit_here);  // a non-finite position counts as moved
      reach2 = std::max(reach2, dot(v, v));
    }
    s.kicks[b].moved = moved_here;
    s.kicks[b].reach = std::sqrt(reach2) * dt_here;
  });
  moved = m.neighbor == NeighborKind::LinkedCells;
  double reach = 0.0;
  for (std::size_t b = 0; b < nb; ++b) moved = moved || s.kicks[b].moved, reach = std::max(reach, s.kicks[b].reach);
  return reach;
}

// the events on Verlet's own path, and their corrections: positions (Verlet moved by dt^2/2 P0 e0
// for a contact touching at t0; the event gives its moment instead), the end state, velocities
// (Verlet gives dt/2 (P0 e0 + P1 e1), the event its impulse instead). Adds the events' work to
// their contacts' lower ids' rows.
template <class L, bool Rot>
void correct_events(const Model& m, State& st, contact::Workspace& c, const std::vector<Vec3>& vr) {
  const Particles& ps = st.particles;
  const double dt = m.dt, t0 = st.time, t1 = t0 + dt;
  contact::Scratch& sc = c.pass;
  contact::StepEnd& end = c.end;
  const QuadraticPath path{ps.x, ps.v, ps.f, ps.inv_mass};
  contact::resolve_events<L>(m, st, c, sc.events, path, t0);
  // (what each event pushes is formed in parallel, each in its own event; the pushes, in order)
  core::parallel_for_events(sc.events.size(), m.threads, [&](std::size_t q) {
    detail::Event& e = sc.events[q];
    e.moment = e.moment - start_force(m, st, c, e, t0) * (0.5 * dt * dt);
  });
  // (the pushes in the events' order, each thread those onto its own range of particles)
  const std::size_t n = ps.size(), ne = sc.events.size();
  core::parallel_ranges(n, ne, m.threads, [&](std::size_t lo, std::size_t hi) {
    for (const auto& e : sc.events)
      if (e.kind != detail::Event::Tension)
        contact::push(st, end.x1, e.k, e.moment, lo, hi);  // (a release: velocities only)
  });
  if (c.split.corrected) c.split.corrected(end.x1);
  contact::refresh<L, Rot>(m, st, c, end.x1, vr, t0, true, &end.v1);
  double over = 0.0;
  if (const auto k = contact::refreshed_unstable(m, st, c, over); k >= 0) contact::fail_overlap(m, st, c, k, over, t1);
  core::parallel_for_events(sc.events.size(), m.threads, [&](std::size_t q) {
    detail::Event& e = sc.events[q];
    const Vec3 end_normal =
        contact::refreshed_normal(m, st, c, end.x1, vr, t1, e);  // (the sample the impulse replaces)
    e.impulse = e.impulse - (start_force(m, st, c, e, t0) + end_normal) * (0.5 * dt);
  });
  core::parallel_ranges(n, ne, m.threads, [&](std::size_t lo, std::size_t hi) {
    for (const auto& e : sc.events) {  // (in the order of their pairs' ids)
      contact::push(st, end.v1, e.k, e.impulse, lo, hi);
      if (const auto i = static_cast<std::size_t>(st.contacts.i[e.k]); i >= lo && i < hi)
        sc.row_work[i] += e.work, sc.row_external[i] += e.wall_work;
    }
  });
  contact::resum_own(m, st, c);
}

// one pass: forces at the step's end (external, own contacts, the partners' contacts below), the
// closing kick, the external forces' work (the trapezoid of their power at the step's ends) and
// the Lees-Edwards boosts' into each particle's row, finiteness, the wrap into the box.
template <bool Rot>
void closing_kick(const Model& m, State& st, contact::Workspace& c, VerletScratch& s, double t_next) {
  const Particles& ps = st.particles;
  const std::size_t n = ps.size(), nb = contact::block_count(n);
  const double dt = m.dt, t0 = st.time, t1 = t0 + dt;
  contact::Scratch& sc = c.pass;
  contact::StepEnd& end = c.end;
  const external::Force ext0(m, st, t0, s.external0), ext1(m, st, t_next, s.external1);
  const bool external = !(m.gravity == Vec3{}) || !m.body_forces.empty();
  const auto& list = c.list;
  // (the arrays by their data, in registers through the loop)
  const Vec3 *F = sc.F.data(), *v0 = ps.v.data();
  const std::int32_t* slot_contact = list.contacts();
  Vec3 *own = sc.own.data(), *v1 = end.v1.data(), *x1 = end.x1.data();
  double* external_work = sc.row_external.data();  // (the moving walls' and events' already)
  const double *inv_mass = ps.inv_mass.data(), *mass = ps.mass.data();
  const neighbor::Box& box = c.box;
  const Vec3* split_from = c.split.from ? c.split.from->data() : nullptr;
  const std::size_t owned = st.owned();
  const double split2 = c.split.reach * c.split.reach;
  core::parallel_for_blocks(nb, m.threads, [&](std::size_t b) {
    // (local copies: the stores below cannot make the compiler read them again)
    const neighbor::Box box_here = box;
    const double dt_here = dt, split2_here = split2;
    const bool external_here = external;
    const external::Force ext0_here = ext0, ext1_here = ext1;
    bool finite = true, split_moved = false;
    // (a ghost's end is its owner's: the owner sends it after the step)
    for (std::size_t i = b * contact::kRowsPerBlock, last = std::min(owned, (b + 1) * contact::kRowsPerBlock); i < last;
         ++i) {
      const Vec3 fe = external_here ? ext1_here.at(i, mass[i]) : Vec3{};
      Vec3 f = fe + own[i];
      Vec3 tq;
      if constexpr (Rot) tq = sc.own_t[i];
      // (the partners below i, up to the last that holds a contact: in a gas, most rows hold none)
      for (std::int32_t q = list.row_begin(i), upper = list.row_upper(i), left = list.lower_contacts(i);
           left > 0 && q < upper; ++q)
        if (const std::int32_t k = slot_contact[q]; k >= 0) {
          f += F[k];
          if constexpr (Rot) f += sc.tangent[k].F, tq += sc.tangent[k].Tj;
          --left;
        }
      own[i] = f;  // the pass's own sums become the forces at the step's end
      const Vec3 v = v1[i] + f * (0.5 * dt_here * inv_mass[i]);
      v1[i] = v;
      if constexpr (Rot) {
        const Vec3 w = end.w1[i] + tq * (0.5 * dt_here * ps.inv_inertia[i]);
        end.w1[i] = w, end.t1[i] = tq;
        finite = finite && std::isfinite(w.x + w.y + w.z);
      }
      if (external_here) external_work[i] += 0.5 * dt_here * (dot(ext0_here.at(i, mass[i]), v0[i]) + dot(fe, v));
      finite = finite && std::isfinite(x1[i].x + x1[i].y + x1[i].z + v.x + v.y + v.z);
      if (const double e = neighbor::wrap_particle(box_here, x1[i], v1[i], mass[i]); e != 0.0) [[unlikely]]
        external_work[i] += e;  // (the shear's work: what the boost gave it)
      if (split_from && i < owned) {
        const Vec3 d = x1[i] + (v1[i] + f * (0.5 * dt_here * inv_mass[i])) * dt_here - split_from[i];
        split_moved = split_moved || !(dot(d, d) <= split2_here);
      }
    }
    s.kicks[b].nonfinite = !finite;
    s.kicks[b].split_moved = split_moved;
  });
  c.split.moved = false;
  for (std::size_t b = 0; b < nb; ++b) c.split.moved = c.split.moved || s.kicks[b].split_moved;
  for (std::size_t b = 0; b < nb; ++b) {
    if (s.kicks[b].nonfinite) {
      std::int32_t i = static_cast<std::int32_t>(b * contact::kRowsPerBlock);
      const auto ok = [&](std::int32_t q) {
        const bool w = !Rot || std::isfinite(end.w1[q].x + end.w1[q].y + end.w1[q].z);
        return w && std::isfinite(end.v1[q].x + end.v1[q].y + end.v1[q].z) &&
               std::isfinite(end.x1[q].x + end.x1[q].y + end.x1[q].z);
      };
      while (ok(i)) ++i;
      contact::fail_nonfinite(m, st, c, i, t1);
    }
  }
}

template <class L, bool Rot>
void step(const Model& m, State& st, contact::Workspace& c, VerletScratch& s) {
  const std::size_t n = st.particles.size();
  const double dt = m.dt, t0 = st.time, t1 = t0 + dt;
  const double t_next = m.start_time + static_cast<double>(st.step + 1) * dt;  // the State's next time
  contact::prepare(m, st, c);
  contact::box_for_step(c, t0, t1);
  contact::StepEnd& end = c.end;
  end.x1.resize(n), end.v1.resize(n);
  // a damping force sees the velocity predicted at the step's end, v0 + dt a0 (second order; the
  // half step's velocity, as LAMMPS uses, makes it first order), the springs grow at the half
  // step's (the midpoint rule)
  if (m.damped) s.predicted.resize(n);
  const std::vector<Vec3>& vr = m.damped ? s.predicted : end.v1;
  if constexpr (Rot) end.w1.resize(n), end.t1.resize(n);

  bool moved = false;
  const double reach = kick_drift<Rot>(m, st, c, s, moved);
  // (a model compiled without particles has no skin to judge by: then the list is rebuilt every step)
  if (m.skin > 0.0 && !(reach <= 0.5 * m.skin)) contact::fail_travel(m, st, c, end.x1, end.v1, t1);
  if (moved) {
    if (const auto i = contact::first_nonfinite(end.x1, end.v1); i >= 0) contact::fail_nonfinite(m, st, c, i, t1);
    contact::rebuild(m, st, c, end.x1);
  } else if (st.step % kRenumberEvery == 0 || contact::scattered(st)) {
    contact::renumber(m, st, c);
  }

  // the fused pass, then the new contacts
  contact::classify<L, Rot>(
      m, st, c, {.x1 = end.x1, .vr = vr, .t0 = t0, .trapezoid = true, .vs = &end.v1, .reach = reach, .chord = &end.v1});
  contact::merge_blocks(m, st, c, t0);
  for (std::size_t b = 0; b < contact::block_count(n); ++b)
    if (const detail::Block& blk = c.pass.blocks[b]; blk.unstable >= 0)
      contact::fail_overlap(m, st, c, blk.unstable, blk.unstable_overlap, t1);

  correct_events<L, Rot>(m, st, c, vr);
  closing_kick<Rot>(m, st, c, s, t_next);

  // nothing can fail any more
  if (c.split.before_commit) c.split.before_commit();
  end.f1.swap(c.pass.own);  // commit takes the forces from end.f1 and gives it the old ones: own's storage next step
  contact::commit(m, st, c);
  c.pass.own.swap(end.f1);
}

}  // namespace

void verlet_step(const Model& m, State& st, contact::Workspace& c, VerletScratch& s) {
  contact::with_law(m, [&]<class L>() {
    if (m.rotation)
      step<L, true>(m, st, c, s);
    else
      step<L, false>(m, st, c, s);
  });
}

}  // namespace fracdem::integrate
