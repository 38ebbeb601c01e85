#pragma once
// The passes of a step over contacts (docs/architecture.md, "One step"):
//   classify  one fused pass over every candidate pair and particle-wall pair at the step's end:
//             geometry once, the law's force for contacts that go on (what LAMMPS does), and a
//             flag for the rest (events: an overlap changing sign, a release state changing;
//             new contacts; confirmed ends);
//   refresh   the end state of the event contacts, and of the contacts of particles an event
//             moved, at the corrected positions;
//   gather    each particle's force: external plus its contacts', in a fixed order;
//   commit    the step's changes into the State, once nothing can fail any more.
// Every pass over particles runs in fixed blocks merged in order: the same bits for any thread count.
#include <algorithm>
#include <cmath>

#include "contact/cache.hpp"
#include "contact/geometry.hpp"
#include "contact/law.hpp"
#include "core/parallel.hpp"

namespace fracdem::contact {

constexpr std::size_t kRowsPerBlock = 256;

inline std::size_t block_count(std::size_t n) { return (n + kRowsPerBlock - 1) / kRowsPerBlock; }

/// The cache describes the State (list, wall slots), built at positions x if it did not.
void prepare(const Model& m, State& st, detail::Cache& c);
/// Rebuild the neighbour list at positions x and point its slots at the State's contacts.
void rebuild(const Model& m, State& st, detail::Cache& c, const std::vector<Vec3>& x);
/// Make contacts for the candidates of every block (in block order) and an event for each; all
/// go into c.events after the blocks' own events. Returns the first unstable block or -1.
void merge_blocks(const Model& m, State& st, detail::Cache& c, double t0);
/// Undo merge_blocks' new contacts (the step failed).
void rollback(State& st, detail::Cache& c);
/// f = external + every contact's force, particle by particle in a fixed order (lower slots,
/// upper slots, walls).
void gather(const Model& m, const State& st, const detail::Cache& c, const std::vector<Vec3>& external,
            std::vector<Vec3>& f);
/// External forces at time t (gravity and body forces), assigned.
void external_forces(const Model& m, const State& st, double t, std::vector<Vec3>& f);
/// Commit the step: event state changes, histories, confirmed ends, the parity, positions
/// (wrapped), velocities, forces, time.
void commit(const Model& m, State& st, detail::Cache& c);
/// Roll back and throw UnstableError: contact k overlaps by `overlap` beyond the bound at t1.
[[noreturn]] void fail_overlap(const Model& m, State& st, detail::Cache& c, std::int32_t k, double overlap, double t1);
/// Roll back and throw UnstableError: particle i has a non-finite position or velocity at t1.
[[noreturn]] void fail_nonfinite(const Model& m, State& st, detail::Cache& c, std::int32_t i, double t1);
/// The first particle whose x or v is not finite, or -1.
std::int32_t first_nonfinite(const std::vector<Vec3>& x, const std::vector<Vec3>& v);
/// Whether every component of x and v is finite (a fixed-block sum: cheap and thread-independent).
bool all_finite(const Model& m, const std::vector<Vec3>& x, const std::vector<Vec3>& v);
/// After refresh: the first contact beyond the overlap bound among the events and the moved
/// particles' contacts, or -1 (with its overlap).
std::int32_t refreshed_unstable(const Model& m, const State& st, const detail::Cache& c, double& overlap);

/// The parity the step in progress writes to.
inline int next(const Contacts& ct) { return 1 - ct.parity; }

/// Lagged maxima: fold the last committed overlap into the stored maxima (max_overlap, and the
/// Walton-Braun peak). Idempotent, so a step that fails has not changed what they mean.
template <class L>
inline void fold_maxima(const Model& m, Contacts& ct, std::size_t k) {
  ContactRecord& r = ct.rec[k];
  const double d = r.overlap[ct.parity];
  if (d > r.max_overlap) r.max_overlap = d;
  if constexpr (L::kPeak) {
    if (m.interactions[r.law].kind == laws::Kind::WaltonBraun && d > ct.state(k)[0]) ct.state(k)[0] = d;
  }
}

/// One contact at the step's end (geometry g, smaller radius rmin, wall w or -1), in classify or
/// refresh: its new overlap and force at [next], its force vector F, or an event, an end, or a
/// flag. Returns the trapezoidal work and wall work it adds (its force acted over the whole step).
template <class L>
[[gnu::always_inline]] inline void end_state(const Model& m, State& st, detail::Cache& c, std::size_t k,
                                             const Geometry& g, double rmin, std::int32_t w, double t0, bool trapezoid,
                                             detail::Block& out) {
  Contacts& ct = st.contacts;
  ContactRecord& r = ct.rec[k];
  const int p = ct.parity, q = 1 - p;
  const double dt = m.dt;
  r.overlap[q] = g.overlap;
  r.force[q] = 0.0;
  c.F[k] = Vec3{};
  const auto event = [&](detail::Event::Kind kind, bool active0) {
    detail::Event e;
    e.k = static_cast<std::int32_t>(k), e.kind = kind, e.active0 = active0;
    out.events.push_back(e);
  };
  switch (r.status) {
    case ContactStatus::Touching: {
      if (g.overlap <= 0.0) {  // the overlap returns to zero inside the step (eq. 13, 15)
        event(detail::Event::End, true);
        return;
      }
      const double P = L::force(m, ct, k, g, dt);
      if (P <= 0.0 && r.no_tension) {  // MODEL.md section 6: no tension
        event(detail::Event::Tension, true);
        out.events.back().p1 = P;
        return;
      }
      r.force[q] = P;
      c.F[k] = g.e * P;
      if (trapezoid) {
        const double P0 = r.force[p];
        out.work += 0.5 * (P0 + P) * (g.overlap - r.overlap[p]);
        if (w >= 0) {
          const Wall& wl = m.walls[w];
          out.wall_work += 0.5 * dt * (P0 * dot(wl.normal, wl.velocity(t0)) + P * dot(wl.normal, wl.velocity(t0 + dt)));
        }
      }
      if (g.overlap > m.max_overlap_fraction * rmin && out.unstable < 0) {
        out.unstable = static_cast<std::int32_t>(k);
        out.unstable_overlap = g.overlap;
      }
      return;
    }
    case ContactStatus::Overlap:
      if (g.overlap > 0.0)  // touching again before the pair separated by eps: the same contact
        event(detail::Event::Retouch, false);
      else if (g.overlap < -m.eps)
        out.removals.push_back(static_cast<std::int32_t>(k));  // the end at t_end stands
      return;
    case ContactStatus::Tension:
      if (g.overlap < -m.eps) out.removals.push_back(static_cast<std::int32_t>(k));
      return;
    case ContactStatus::Free:
      return;
  }
}

/// The fused pass at the step's end: positions x1, rate velocities vr (Verlet: the half-step
/// velocity, as in LAMMPS), time t0 + dt. Each particle's row of upper slots and its walls.
template <class L>
void classify(const Model& m, State& st, detail::Cache& c, const std::vector<Vec3>& x1, const std::vector<Vec3>& vr,
              double t0, bool trapezoid) {
  const Particles& P = st.particles;
  const std::size_t n = P.size(), nw = m.walls.size();
  const double t1 = t0 + m.dt;
  const neighbor::Box& box = c.box;
  const neighbor::List& list = c.list;
  const std::size_t nb = block_count(n);
  if (c.blocks.size() < nb) c.blocks.resize(nb);
  if (c.F.size() < st.contacts.capacity()) c.F.resize(st.contacts.capacity());
  core::parallel_for_blocks(nb, m.threads, [&](std::size_t b) {
    detail::Block& out = c.blocks[b];
    out.clear();
    const std::size_t end = std::min(n, (b + 1) * kRowsPerBlock);
    for (std::size_t i = b * kRowsPerBlock; i < end; ++i) {
      const Vec3 xi = x1[i], vi = vr[i];
      const double ri = P.radius[i];
      for (std::int32_t s = list.row_upper(i); s < list.row_end(i); ++s) {
        const std::int32_t j = list.partner[s];
        const Vec3 d = box.separation(xi, x1[j]);
        const double R = ri + P.radius[j];
        const std::int32_t k = list.contact[s];
        if (k < 0) {
          if (dot(d, d) < R * R) out.begins.push_back({static_cast<std::int32_t>(i), j});
          continue;
        }
        fold_maxima<L>(m, st.contacts, k);
        end_state<L>(m, st, c, k, pair_geometry(ri, P.radius[j], d, vr[j] - vi), std::min(ri, P.radius[j]), -1, t0,
                     trapezoid, out);
      }
      for (std::size_t w = 0; w < nw; ++w) {
        const std::int32_t k = c.wall_contact[i * nw + w];
        if (k < 0) {
          if (wall_overlap(m.walls[w], t1, ri, xi) > 0.0)
            out.begins.push_back({static_cast<std::int32_t>(i), wall_partner(static_cast<std::int32_t>(w))});
          continue;
        }
        fold_maxima<L>(m, st.contacts, k);
        end_state<L>(m, st, c, k, wall_geometry(m.walls[w], t1, ri, xi, vi), ri, static_cast<std::int32_t>(w), t0,
                     trapezoid, out);
      }
    }
  });
}

/// The geometry of contact k at positions x, rate velocities v, time t.
inline Geometry state_geometry(const Model& m, const State& st, const detail::Cache& c, const std::vector<Vec3>& x,
                               const std::vector<Vec3>& v, double t, std::size_t k) {
  const Contacts& ct = st.contacts;
  const Particles& P = st.particles;
  const std::int32_t i = ct.i[k], j = ct.j[k];
  if (j < 0) return wall_geometry(m.walls[wall_of(j)], t, P.radius[i], x[i], v[i]);
  return pair_geometry(P.radius[i], P.radius[j], c.box.separation(x[i], x[j]), v[j] - v[i]);
}

inline double smaller_radius(const State& st, std::size_t k) {
  const auto& ct = st.contacts;
  const auto& r = st.particles.radius;
  return ct.j[k] >= 0 ? std::min(r[ct.i[k]], r[ct.j[k]]) : r[ct.i[k]];
}

/// The end state at the corrected positions x1 (rate velocities vr) of every event contact and of
/// every other contact of a particle an event moved (c.moved_list); the work those changes add
/// goes to the blocks' sums through c.moved_work. Flags instability in c.blocks[0].
template <class L>
void refresh(const Model& m, State& st, detail::Cache& c, const std::vector<Vec3>& x1, const std::vector<Vec3>& vr,
             double t0, bool trapezoid) {
  Contacts& ct = st.contacts;
  const double dt = m.dt, t1 = t0 + dt;
  const int q = next(ct);
  // event contacts: their force at the end (zero once released)
  core::parallel_for(c.events.size(), m.threads, [&](std::size_t e) {
    detail::Event& ev = c.events[e];
    const std::size_t k = static_cast<std::size_t>(ev.k);
    const Geometry g = state_geometry(m, st, c, x1, vr, t1, k);
    ct.rec[k].overlap[q] = g.overlap;
    ct.rec[k].force[q] = 0.0;
    c.F[k] = Vec3{};
    if (ev.kind == detail::Event::Begin || ev.kind == detail::Event::Retouch) {
      const double P = L::force(m, ct, k, g, dt - ev.h0);
      if (P <= 0.0 && ct.rec[k].no_tension) {
        ev.cut = true;
      } else {
        ct.rec[k].force[q] = P;
        c.F[k] = g.e * P;
      }
    }
  });
  // the other contacts of moved particles, each once: by its particle i unless only j moved
  const neighbor::List& list = c.list;
  const std::size_t nw = m.walls.size(), nm = c.moved_list.size();
  c.moved_work.assign(nm, 0.0);
  c.moved_wall_work.assign(nm, 0.0);
  c.moved_unstable.assign(nm, -1);
  c.moved_unstable_overlap.assign(nm, 0.0);
  core::parallel_for(nm, m.threads, [&](std::size_t q_) {
    const std::int32_t p = c.moved_list[q_];
    detail::Block scratch;  // no begins or removals come out of a refresh
    const auto redo = [&](std::int32_t k, std::int32_t w) {
      if (k < 0 || c.in_event[k]) return;
      if (ct.i[k] != p && c.moved[ct.i[k]]) return;  // its own particle i refreshes it
      const Geometry g = state_geometry(m, st, c, x1, vr, t1, k);
      if (ct.rec[k].status != ContactStatus::Touching) {  // released: its overlap only (the history's)
        ct.rec[k].overlap[q] = g.overlap;
        return;
      }
      const double P0 = ct.force(k), P1 = ct.rec[k].force[q];
      double old_work = 0.0, old_wall = 0.0;
      if (trapezoid) {
        old_work = 0.5 * (P0 + P1) * (ct.rec[k].overlap[q] - ct.overlap(k));
        if (w >= 0) {
          const Wall& wl = m.walls[w];
          old_wall = 0.5 * dt * (P0 * dot(wl.normal, wl.velocity(t0)) + P1 * dot(wl.normal, wl.velocity(t1)));
        }
      }
      scratch.clear();
      end_state<L>(m, st, c, k, g, smaller_radius(st, k), w, t0, trapezoid, scratch);
      if (!scratch.events.empty()) {
        // the corrected positions would make it an event: no force at the step's end; the next
        // step sees it as it is
        scratch.work = trapezoid ? 0.5 * P0 * (g.overlap - ct.overlap(k)) : 0.0;
        scratch.wall_work = 0.0;
        if (trapezoid && w >= 0) scratch.wall_work = 0.5 * dt * P0 * dot(m.walls[w].normal, m.walls[w].velocity(t0));
      }
      c.moved_work[q_] += scratch.work - old_work;
      c.moved_wall_work[q_] += scratch.wall_work - old_wall;
      if (scratch.unstable >= 0 && c.moved_unstable[q_] < 0)
        c.moved_unstable[q_] = scratch.unstable, c.moved_unstable_overlap[q_] = scratch.unstable_overlap;
    };
    for (std::int32_t s = list.row_begin(p); s < list.row_end(p); ++s) redo(list.contact[s], -1);
    for (std::size_t w = 0; w < nw; ++w)
      redo(c.wall_contact[static_cast<std::size_t>(p) * nw + w], static_cast<std::int32_t>(w));
  });
}

}  // namespace fracdem::contact
