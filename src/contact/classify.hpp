#pragma once
// classify: one fused pass over every candidate pair and particle-wall pair at the step's end:
// geometry once, the law's force for contacts that go on (what LAMMPS does), and a flag for the
// rest (events: an overlap changing sign, a release state changing; new contacts; confirmed ends).
#include <algorithm>
#include <array>
#include <cmath>

#include "contact/friction.hpp"
#include "contact/geometry.hpp"
#include "contact/law.hpp"
#include "contact/walls.hpp"
#include "contact/workspace.hpp"
#include "core/capacity.hpp"
#include "core/parallel.hpp"

namespace fracdem::contact {

/// Lagged maxima: fold the last committed overlap into the stored maxima (max_overlap, and a
/// law's own, Walton-Braun's peak). Idempotent, so a step that fails has not changed what they mean.
template <class L>
inline void fold_maxima(const Model& m, Contacts& ct, std::size_t k) {
  ContactRecord& r = ct.rec[k];
  const double d = r.overlap[ct.parity];
  if (d > r.max_overlap) r.max_overlap = d;
  if constexpr (L::kPeak) L::fold(m, r, ct.state(k), d);
}

/// What end_state reads of the model and the step, held by value: the stores to contact records
/// cannot then make the compiler read them again.
struct Params {
  double dt, eps, frac, t0;
  int p;           // the committed parity
  bool trapezoid;  // the integrator's force acts over the whole step (Verlet): trapezoidal work
  static Params of(const Model& m, const Contacts& ct, double t0, bool trapezoid) {
    return {m.dt, m.eps, m.max_overlap_fraction, t0, ct.parity, trapezoid};
  }
};

/// The law's coefficients every contact shares, where the model has one interaction and they do
/// not depend on the pair: copied into `here` (a pass's local copy, kept in registers rather than
/// read from the table for each contact). Else null.
inline const double* shared_coefficients(const Model& m, const Contacts& ct, double (&here)[2]) {
  if (m.interactions.size() != 1 || ct.has_pair_coefficients()) return nullptr;
  here[0] = ct.law_coef[0], here[1] = ct.law_coef[1];
  return here;
}

/// A contact with a moving wall in the trapezoid of the wall's work: the power of its normal force
/// per newton, -e.v_w, at the step's start and end (contact/walls.hpp).
struct MovingWall {
  double start, end;
};

/// One contact at the step's end (geometry g, smaller radius rmin, a moving wall or null), in
/// classify or refresh: its new overlap and force at [1 - parity] and its force vector F, or an
/// event, an end, or a flag; the trapezoidal work of a contact that goes on goes to out. Returns F.
template <class L>
[[gnu::always_inline]] inline Vec3 end_state(const Model& m, Contacts& ct, Vec3* F, std::size_t k, const Geometry& g,
                                             double rmin, const MovingWall* wall, const Params& pr, detail::Block& out,
                                             const double* fixed = nullptr) {
  ContactRecord& r = ct.rec[k];
  const int p = pr.p, q = 1 - p;
  r.overlap[q] = g.overlap;
  if (r.status == ContactStatus::Touching && g.overlap > 0.0) [[likely]] {
    const Force fc = L::force(m, ct, k, g, pr.dt, fixed);
    const double P = fc.P;
    if (!(P <= 0.0 && r.no_tension)) [[likely]] {
      const double P0 = r.force[p], d0 = r.overlap[p];
      r.force[q] = P;
      const Vec3 f = fc.F;
      F[k] = f;
      if (pr.trapezoid) {
        out.work += 0.5 * (P0 + P) * (g.overlap - d0);
        if (wall) [[unlikely]]  // a moving wall's work: the trapezoid of (-P e).v_w (the rest: tangential)
          out.wall_work += 0.5 * pr.dt * (P0 * wall->start + P * wall->end);
      }
      if (g.overlap > pr.frac * rmin && out.unstable < 0) [[unlikely]] {
        out.unstable = static_cast<std::int32_t>(k);
        out.unstable_overlap = g.overlap;
      }
      return f;
    }
    // docs/model.md, "Contacts: begin, end": no tension, the contact ends where P reaches zero
    detail::Event e;
    e.k = static_cast<std::int32_t>(k), e.kind = detail::Event::Tension, e.active0 = true, e.work = P;
    out.events.push_back(e);
  } else if (r.status ==
             ContactStatus::Touching) {  // the overlap returns to zero inside the step (the paper's eq. 13, 15)
    detail::Event e;
    e.k = static_cast<std::int32_t>(k), e.kind = detail::Event::End, e.active0 = true;
    out.events.push_back(e);
  } else if (r.status == ContactStatus::Overlap && g.overlap > 0.0) {
    // touching again before the pair separated by eps: the same contact goes on
    detail::Event e;
    e.k = static_cast<std::int32_t>(k), e.kind = detail::Event::Retouch, e.active0 = false;
    out.events.push_back(e);
  } else if (r.status == ContactStatus::Tension && g.overlap > 0.0) {
    // released by the no-tension rule, still overlapping: it acts again once the pair presses
    // (its force turns positive: its history went on meanwhile)
    if (L::force(m, ct, k, g, pr.dt).P > 0.0) {
      detail::Event e;
      e.k = static_cast<std::int32_t>(k), e.kind = detail::Event::Engage, e.active0 = false;
      out.events.push_back(e);
    }
  } else if (g.overlap < -pr.eps) {
    out.removals.push_back(static_cast<std::int32_t>(k));  // released and apart by eps: the end stands
  }
  r.force[q] = 0.0;
  F[k] = Vec3{};
  return Vec3{};
}

/// Whether contact k, given its end state, acts on at the step's end (not an event, not released).
inline bool acts_on(const ContactRecord& r, double overlap, int q) {
  return r.status == ContactStatus::Touching && overlap > 0.0 && !(r.force[q] <= 0.0 && r.no_tension);
}

/// What classify reads of the step besides the State and the workspace.
struct ClassifyInputs {
  const std::vector<Vec3>& x1;  // positions at the step's end
  // rate velocities: Verlet with a dashpot the velocity predicted at the step's end, else the half step's
  const std::vector<Vec3>& vr;
  double t0;       // the step's start
  bool trapezoid;  // the force acts over the whole step (Verlet): trapezoidal work, the springs grow here
  // the springs grow by the slip at these velocities (Verlet: the half step's, the midpoint rule); null: vr
  const std::vector<Vec3>* vs = nullptr;
  // `reach` bounds how far any particle moved over the step, and `chord` (when given) holds each
  // particle's displacement over it divided by dt: a pair apart at the step's end but closer than
  // R + 2 reach may have touched inside it, where the chord of its separation passes within R (a transit)
  double reach = 0.0;
  const std::vector<Vec3>* chord = nullptr;
  const std::array<Vec3, 2>* grown = nullptr;  // RK4: per contact slot, the springs' growth over its stages
};

/// Whether a pair apart at the step's end (separation d, d2 = |d|^2, touching distance R) touched
/// inside the step: the chord runs from d - D to d (D the relative displacement), receding at its
/// end, approaching at its start, and the line's distance from the centre below R.
inline bool transits(const Vec3& d, double d2, double R, const Vec3& D) {
  const double a = dot(d, D), DD = dot(D, D);
  return a > 0.0 && a < DD && (d2 - R * R) * DD < a * a;
}

/// A candidate pair apart at the step's start, closer than R + near at its end (separation d,
/// d2 = |d|^2): a begin when it overlaps, or when its chord (ch: displacements over dt) passes
/// within R inside the step.
[[gnu::noinline]] inline void near_pair(const neighbor::Box& box, detail::Block& out, std::int32_t i, std::int32_t j,
                                        std::int32_t at, const Vec3& d, double d2, double R, const Vec3* ch,
                                        const Vec3& xi, const Vec3& xj, double dt) {
  if (d2 < R * R)
    out.begins.push_back({i, j, at});
  else if (transits(d, d2, R, box.relative_velocity(xi, xj, ch[j] - ch[i]) * dt))
    out.begins.push_back({i, j, at, true});
}

/// Particle i's walls in the fused pass (at x, rate velocity v, friction's velocity u, angular
/// velocity w): their end states (and new contacts) into out, friction through `tangential`.
/// Returns the force of i's wall contacts on their walls.
template <class L, bool Rot, class Tangential>
inline Vec3 wall_row(const Model& m, State& st, Scratch& sc, Vec3* F, const std::int32_t* contacts, std::size_t i,
                     const Vec3& x, const Vec3& v, const Vec3& u, const Vec3& w1, const Params& pr, bool trapezoid,
                     detail::Block& out, Tangential& tangential) {
  Contacts& ct = st.contacts;
  const double ri = st.particles.radius[i];
  const bool view = Rot || m.vector_offset >= 0;  // friction, or the vector overlap's part off the normal
  Vec3 on;
  for (std::size_t w = 0; w < m.walls.size(); ++w) {
    const Wall& wl = m.walls[w];
    const std::int32_t k = contacts[w];
    if (k < 0) {
      if (wall_overlap(wl, sc.poses1[w], ri, x) > 0.0)
        out.begins.push_back({static_cast<std::int32_t>(i), wall_partner(static_cast<std::int32_t>(w))});
      continue;
    }
    fold_maxima<L>(m, ct, k);
    const WallContact wc = contact::wall_contact(wl, sc.poses1[w], ri, x, v);
    if (!(trapezoid && wl.moves())) [[likely]] {
      on += end_state<L>(m, ct, F, k, wc.g, ri, nullptr, pr, out);
      if (view) tangential(k, wc.g, wall_partners(wc, ri, u, w1));
      continue;
    }
    // a moving wall's work over the step: the trapezoid from the contact at the step's start
    const WallContact w0 = contact::wall_contact(wl, sc.poses0[w], ri, st.particles.x[i], st.particles.v[i]);
    const MovingWall mw{-dot(w0.g.e, w0.vw), -dot(wc.g.e, wc.vw)};
    on += end_state<L>(m, ct, F, k, wc.g, ri, &mw, pr, out);
    if (view) tangential(k, wc.g, wall_partners(wc, ri, u, w1));
    const int q = 1 - pr.p;
    out.wall_work += moving_wall_tangential(m, ct, k, q, w0, wc, pr.dt, Rot ? &sc.tangent[k] : nullptr,
                                            acts_on(ct.rec[k], wc.g.overlap, q) ? F[k] : Vec3{});
  }
  return on;
}

/// The fused pass at the step's end. Each particle's row of upper slots and its walls; its own
/// contacts' force on it goes to pass.own. Rot: particles rotate (angular velocities end.w1):
/// friction and torques too, the torques of i's own contacts into pass.own_t.
template <class L, bool Rot = false>
void classify(const Model& m, State& st, Workspace& c, const ClassifyInputs& in) {
  const Particles& ps = st.particles;
  Contacts& ct = st.contacts;
  Scratch& sc = c.pass;
  const std::size_t n = ps.size(), nw = m.walls.size(), owned = st.owned();
  const std::size_t nb = block_count(n);
  if (sc.blocks.size() < nb) sc.blocks.resize(nb);
  if (sc.F.size() < ct.capacity()) core::grow(sc.F, ct.capacity());
  sc.own.resize(n), sc.row_work.resize(n), sc.row_external.resize(n);
  if constexpr (Rot) {
    sc.own_t.resize(n);
    if (sc.tangent.size() < ct.capacity()) core::grow(sc.tangent, ct.capacity());
  }
  const Params pr = Params::of(m, ct, in.t0, in.trapezoid);
  const int q = 1 - pr.p;
  wall_poses(m, st, in.t0, sc);
  core::parallel_for_blocks(nb, m.threads, [&](std::size_t b) {
    detail::Block& out = sc.blocks[b];
    out.clear();
    double fixed_here[2];
    const double* fixed = shared_coefficients(m, ct, fixed_here);
    const neighbor::Box box = c.box;  // a local copy: no reloads after the stores below
    const std::int32_t* partner = c.list.partner.data();
    const std::int32_t* slot_contact = c.list.contacts();
    const std::int32_t* wall_contact = c.wall_contact.data();
    const Vec3* x = in.x1.data();
    const Vec3* v = in.vr.data();
    const Vec3* u = (in.vs ? *in.vs : in.vr).data();
    const Vec3* ch = in.chord ? in.chord->data() : nullptr;
    // 0: no transit is looked for; under Lees-Edwards shear the images slide by speed dt besides
    const double near = in.chord ? 2.0 * in.reach + std::abs(c.box.speed) * pr.dt : 0.0;
    const std::array<Vec3, 2>* grown = in.grown;
    const bool trapezoid = in.trapezoid;
    const bool vector = m.vector_offset >= 0;  // some interaction has the vector overlap
    const double* radius = ps.radius.data();
    const Vec3* w1 = c.end.w1.data();
    Vec3* F = sc.F.data();
    const std::size_t end = std::min(n, (b + 1) * kRowsPerBlock);
    for (std::size_t i = b * kRowsPerBlock; i < end; ++i) {
      const Vec3 xi = x[i], vi = v[i];
      const double ri = radius[i];
      Vec3 own;    // the force of i's own contacts on it (-P e), in row order
      Vec3 own_t;  // their torque on it (Rot)
      // friction of contact k (acting on at the step's end) from its end state g, and the part of a
      // vector-overlap force off the normal (its torques where particles rotate, its work)
      const auto tangential = [&](std::int32_t k, const Geometry& g, const Partners& pp) {
        const bool acts = acts_on(ct.rec[k], g.overlap, q);
        double w = 0.0;
        if constexpr (Rot) {
          detail::Tangent& tg = sc.tangent[k];
          double* half = friction_half(m, ct, k, q);
          if (!acts) return tangent_none(m, tg, half);
          const Vec3* springs = grown ? grown[k].data() : nullptr;  // RK4: the springs grew by its stages
          w = tangent_state(m, ct, k, g, ct.rec[k].force[q], pp, pr.dt, tg, half, springs);
          if (vector) [[unlikely]]
            off_normal_torques(F[k], ct.rec[k].force[q], g, pp, tg);
          own -= tg.F;
          own_t += tg.Ti;
        }
        if (vector && acts) [[unlikely]]
          w += off_normal_work(F[k], ct.rec[k].force[q], committed_off_normal(m, ct, k), g, pp, pr.dt);
        if (trapezoid) out.work += w;
      };
      for (std::int32_t s = c.list.row_upper(i), e = c.list.row_end(i); s < e; ++s) {
        const std::int32_t j = partner[s];
        const Vec3 d = box.separation(xi, x[j]);
        const double R = ri + radius[j];
        const std::int32_t k = slot_contact[s];
        if (k < 0) {
          // (most candidate slots end here: what is rare is kept out of line, so that this loop
          // keeps its values in registers)
          if (const double d2 = dot(d, d); d2 < (R + near) * (R + near)) [[unlikely]]
            near_pair(box, out, static_cast<std::int32_t>(i), j, s, d, d2, R, ch, xi, x[j], pr.dt);
          continue;
        }
        if constexpr (L::kMemory)
          if (static_cast<std::size_t>(k) + kAhead < ct.capacity()) prefetch_memory(ct, k + kAhead);
        fold_maxima<L>(m, ct, k);
        const Geometry g = pair_geometry(ri, radius[j], d, box.relative_velocity(xi, x[j], v[j] - vi));
        own -= end_state<L>(m, ct, F, k, g, std::min(ri, radius[j]), nullptr, pr, out, fixed);
        if (Rot || vector)
          tangential(k, g,
                     pair_partners(ri, radius[j], g.overlap, box.relative_velocity(xi, x[j], u[j] - u[i]),
                                   Rot ? w1[i] : Vec3{}, Rot ? w1[j] : Vec3{}));
      }
      if (nw > 0 && i < owned) {  // (a ghost's walls are its owner's)
        // most particles touch no wall and begin to touch none: then their walls' pass is not called
        bool quiet = true;
        for (std::size_t w = 0; w < nw && quiet; ++w)
          quiet = wall_contact[i * nw + w] < 0 && !(wall_overlap(m.walls[w], sc.poses1[w], ri, xi) > 0.0);
        if (!quiet)
          own -= wall_row<L, Rot>(m, st, sc, F, wall_contact + i * nw, i, xi, vi, u[i], Rot ? w1[i] : Vec3{}, pr,
                                  trapezoid, out, tangential);
      }
      sc.own[i] = own;
      if constexpr (Rot) sc.own_t[i] = own_t;
      sc.row_work[i] = out.work, sc.row_external[i] = out.wall_work;
      out.work = out.wall_work = 0.0;
    }
  });
}

}  // namespace fracdem::contact
