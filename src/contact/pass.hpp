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
#include "contact/friction.hpp"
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
/// Renumber the contacts in the order the passes visit them (each row's pairs, then its walls),
/// so that the passes stream through the contact records.
void renumber(const Model& m, State& st, detail::Cache& c);
/// Make contacts for the candidates of every block (in block order) and an event for each; all
/// go into c.events after the blocks' own events. Returns the first unstable block or -1.
void merge_blocks(const Model& m, State& st, detail::Cache& c, double t0);
/// Undo merge_blocks' new contacts (the step failed).
void rollback(State& st, detail::Cache& c);
/// The own sums of the rows whose contacts' forces refresh changed (c.own = what classify
/// summed, again): the rows of the event contacts.
void resum_own(const Model& m, State& st, detail::Cache& c);
/// f = external + every contact's force, particle by particle in a fixed order (lower slots,
/// upper slots, walls); with `torque`, friction's forces (c.tangent) too, and the torques.
void gather(const Model& m, const State& st, const detail::Cache& c, const std::vector<Vec3>& external,
            std::vector<Vec3>& f, std::vector<Vec3>* torque = nullptr);
/// External forces at time t (gravity and body forces), assigned.
void external_forces(const Model& m, const State& st, double t, std::vector<Vec3>& f);

/// The external force on particle i at a time, formed where it is needed (no pass of its own)
/// unless a body force acts on listed particles only: then from `listed`, filled by
/// external_forces. Either way the same sum in the same order as external_forces.
class External {
 public:
  External(const Model& m, const State& st, double t, std::vector<Vec3>& listed);
  Vec3 at(std::size_t i, double mass) const {
    if (listed_) return (*listed_)[i];
    Vec3 f = gravity_ * mass;
    for (int b = 0; b < count_; ++b) f += all_[b];
    return f;
  }

 private:
  static constexpr int kInline = 8;
  Vec3 gravity_;
  Vec3 all_[kInline];
  int count_ = 0;
  const std::vector<Vec3>* listed_ = nullptr;
};
/// Commit the step: event state changes, histories, confirmed ends, the parity, positions
/// (wrapped), velocities, forces, time.
void commit(const Model& m, State& st, detail::Cache& c);
/// Roll back and throw UnstableError: contact k overlaps by `overlap` beyond the bound at t1.
[[noreturn]] void fail_overlap(const Model& m, State& st, detail::Cache& c, std::int32_t k, double overlap, double t1);
/// Roll back and throw UnstableError: particle i has a non-finite position or velocity at t1.
[[noreturn]] void fail_nonfinite(const Model& m, State& st, detail::Cache& c, std::int32_t i, double t1);
/// A particle moved more than half the neighbour skin in one step (x1: the step's end, unwrapped):
/// a pair could have met inside the step unlisted. Names the particle that moved furthest (or the
/// first non-finite one), rolls the step back, throws UnstableError.
[[noreturn]] void fail_travel(const Model& m, State& st, detail::Cache& c, const std::vector<Vec3>& x1,
                              const std::vector<Vec3>& v1, double t1);
/// The first particle whose x or v is not finite, or -1.
std::int32_t first_nonfinite(const std::vector<Vec3>& x, const std::vector<Vec3>& v);
/// Whether every component of x and v is finite (a fixed-block sum: cheap and thread-independent).
bool all_finite(const Model& m, const std::vector<Vec3>& x, const std::vector<Vec3>& v);
/// After refresh: the first event contact beyond the overlap bound, or -1 (with its overlap).
std::int32_t refreshed_unstable(const Model& m, const State& st, const detail::Cache& c, double& overlap);

/// Apply a pair vector d (a moment or an impulse) to contact k's partners: -d / m_i to y[i],
/// +d / m_j to y[j] (a wall takes nothing).
inline void push(const State& st, std::vector<Vec3>& y, std::int32_t k, const Vec3& d) {
  const auto& P = st.particles;
  const std::int32_t i = st.contacts.i[k], j = st.contacts.j[k];
  y[i] -= d * P.inv_mass[i];
  if (j >= 0) y[j] += d * P.inv_mass[j];
}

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

/// One contact at the step's end (geometry g, smaller radius rmin, wall w or -1), in classify or
/// refresh: its new overlap and force at [1 - parity] and its force vector F, or an event, an end,
/// or a flag; the trapezoidal work of a contact that goes on goes to out. Returns F.
template <class L>
[[gnu::always_inline]] inline Vec3 end_state(const Model& m, Contacts& ct, Vec3* F, std::size_t k, const Geometry& g,
                                             double rmin, std::int32_t w, const Params& pr, detail::Block& out) {
  ContactRecord& r = ct.rec[k];
  const int p = pr.p, q = 1 - p;
  r.overlap[q] = g.overlap;
  if (r.status == ContactStatus::Touching && g.overlap > 0.0) [[likely]] {
    const double P = L::force(m, ct, k, g, pr.dt);
    if (!(P <= 0.0 && r.no_tension)) [[likely]] {
      const double P0 = r.force[p], d0 = r.overlap[p];
      r.force[q] = P;
      const Vec3 f = g.e * P;
      F[k] = f;
      if (pr.trapezoid) {
        out.work += 0.5 * (P0 + P) * (g.overlap - d0);
        if (w >= 0) [[unlikely]] {
          const Wall& wl = m.walls[w];
          out.wall_work +=
              0.5 * pr.dt * (P0 * dot(wl.normal, wl.velocity(pr.t0)) + P * dot(wl.normal, wl.velocity(pr.t0 + pr.dt)));
        }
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
  } else if (r.status == ContactStatus::Touching) {  // the overlap returns to zero inside the step (eq. 13, 15)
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
    if (L::force(m, ct, k, g, pr.dt) > 0.0) {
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

/// The fused pass at the step's end: positions x1, rate velocities vr (Verlet with a dashpot: the
/// velocity predicted at the step's end; else the half step's), time t0 + dt. Each particle's row
/// of upper slots and its walls; its own contacts' force on it goes to c.own.
/// Rot: particles rotate (angular velocities c.w1): friction and torques too, the torques of i's
/// own contacts into c.own_t; the springs grow by the slip at velocities vs (Verlet: the half
/// step's, the midpoint rule), or at vr where vs is null.
/// `reach` bounds how far any particle moved over the step, and `chord` (when given) holds each
/// particle's displacement over it divided by dt: a pair apart at the step's end but closer than
/// R + 2 reach may have touched inside it, where the chord of its separation passes within R
/// (a transit).
template <class L, bool Rot = false>
void classify(const Model& m, State& st, detail::Cache& c, const std::vector<Vec3>& x1, const std::vector<Vec3>& vr,
              double t0, bool trapezoid, const std::vector<Vec3>* vs = nullptr, double reach = 0.0,
              const std::vector<Vec3>* chord = nullptr) {
  const Particles& P = st.particles;
  Contacts& ct = st.contacts;
  const std::size_t n = P.size(), nw = m.walls.size();
  const double t1 = t0 + m.dt;
  const std::size_t nb = block_count(n);
  if (c.blocks.size() < nb) c.blocks.resize(nb);
  if (c.F.size() < ct.capacity()) c.F.resize(ct.capacity());
  c.own.resize(n);
  if constexpr (Rot) {
    c.own_t.resize(n);
    if (c.tangent.size() < ct.capacity()) c.tangent.resize(ct.capacity());
  }
  const Params pr = Params::of(m, ct, t0, trapezoid);
  const int q = 1 - pr.p;
  core::parallel_for_blocks(nb, m.threads, [&](std::size_t b) {
    detail::Block& out = c.blocks[b];
    out.clear();
    const neighbor::Box box = c.box;  // a local copy: no reloads after the stores below
    const std::int32_t* partner = c.list.partner.data();
    const std::int32_t* slot_contact = c.list.contact.data();
    const std::int32_t* wall_contact = c.wall_contact.data();
    const Vec3* x = x1.data();
    const Vec3* v = vr.data();
    const Vec3* u = (vs ? *vs : vr).data();
    const Vec3* ch = chord ? chord->data() : nullptr;
    const double near = chord ? 2.0 * reach : 0.0;  // 0: no transit is looked for
    const double* radius = P.radius.data();
    Vec3* F = c.F.data();
    const std::size_t end = std::min(n, (b + 1) * kRowsPerBlock);
    for (std::size_t i = b * kRowsPerBlock; i < end; ++i) {
      const Vec3 xi = x[i], vi = v[i];
      const double ri = radius[i];
      Vec3 own;    // the force of i's own contacts on it (-P e), in row order
      Vec3 own_t;  // their torque on it (Rot)
      // friction of contact k (acting on at the step's end) from its end state g
      const auto friction = [&](std::int32_t k, const Geometry& g, const Partners& pp) {
        detail::Tangent& tg = c.tangent[k];
        double* half = friction_half(m, ct, k, q);
        if (!acts_on(ct.rec[k], g.overlap, q)) {
          tangent_none(m, tg, half);
          return;
        }
        const Vec3* grown = trapezoid ? nullptr : c.grown[k].data();  // RK4: the springs grew by its stages
        const double w = tangent_state(m, ct, k, g, ct.rec[k].force[q], pp, pr.dt, tg, half, grown);
        if (trapezoid) out.work += w;
        own -= tg.F;
        own_t += tg.Ti;
      };
      for (std::int32_t s = c.list.row_upper(i), e = c.list.row_end(i); s < e; ++s) {
        const std::int32_t j = partner[s];
        const Vec3 d = box.separation(xi, x[j]);
        const double R = ri + radius[j];
        const std::int32_t k = slot_contact[s];
        if (k < 0) {
          const double d2 = dot(d, d);
          if (d2 < R * R) [[unlikely]] {
            out.begins.push_back({static_cast<std::int32_t>(i), j});
          } else if (d2 < (R + near) * (R + near)) [[unlikely]] {
            // the chord runs from d - D to d (D the relative displacement): receding at its end,
            // approaching at its start, and the line's distance from the centre below R
            const Vec3 D = (ch[j] - ch[i]) * pr.dt;
            const double a = dot(d, D), DD = dot(D, D);
            if (a > 0.0 && a < DD && (d2 - R * R) * DD < a * a)
              out.begins.push_back({static_cast<std::int32_t>(i), j, true});
          }
          continue;
        }
        if constexpr (L::kMemory)
          if (static_cast<std::size_t>(k) + kAhead < ct.capacity()) prefetch_memory(ct, k + kAhead);
        fold_maxima<L>(m, ct, k);
        const Geometry g = pair_geometry(ri, radius[j], d, v[j] - vi);
        own -= end_state<L>(m, ct, F, k, g, std::min(ri, radius[j]), -1, pr, out);
        if constexpr (Rot) friction(k, g, pair_partners(ri, radius[j], g.overlap, u[j] - u[i], c.w1[i], c.w1[j]));
      }
      for (std::size_t w = 0; w < nw; ++w) {
        const std::int32_t k = wall_contact[i * nw + w];
        if (k < 0) {
          if (wall_overlap(m.walls[w], t1, ri, xi) > 0.0)
            out.begins.push_back({static_cast<std::int32_t>(i), wall_partner(static_cast<std::int32_t>(w))});
          continue;
        }
        fold_maxima<L>(m, ct, k);
        const Geometry g = wall_geometry(m.walls[w], t1, ri, xi, vi);
        own -= end_state<L>(m, ct, F, k, g, ri, static_cast<std::int32_t>(w), pr, out);
        if constexpr (Rot) friction(k, g, wall_partners(m.walls[w], t1, ri, g.overlap, u[i], c.w1[i]));
      }
      c.own[i] = own;
      if constexpr (Rot) c.own_t[i] = own_t;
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

/// Friction's view of contact k in geometry g at velocities v, angular velocities w, time t.
inline Partners state_partners(const Model& m, const State& st, const std::vector<Vec3>& v, const std::vector<Vec3>& w,
                               double t, std::size_t k, const Geometry& g) {
  const Contacts& ct = st.contacts;
  const Particles& P = st.particles;
  const std::int32_t i = ct.i[k], j = ct.j[k];
  if (j < 0) return wall_partners(m.walls[wall_of(j)], t, P.radius[i], g.overlap, v[i], w[i]);
  return pair_partners(P.radius[i], P.radius[j], g.overlap, v[j] - v[i], w[i], w[j]);
}

/// The end state of the event contacts at the corrected positions x1 (rate velocities vr): their
/// overlap, and their force (zero once released; a begin or re-touch whose force is not positive
/// under the no-tension rule is released at the step's end). The other contacts of the particles
/// an event moved keep the state classify gave them: the correction is O(dt^2 P/m), and what it
/// would change of their force O(dt^3) per event (docs/model.md measures it).
/// Rot: friction of the event contacts too (a begin's springs from where it begins; `release_work`:
/// the work of a released one's start force, when the integrator does not sample it itself).
template <class L, bool Rot = false>
void refresh(const Model& m, State& st, detail::Cache& c, const std::vector<Vec3>& x1, const std::vector<Vec3>& vr,
             double t0, bool release_work = true, const std::vector<Vec3>* vs = nullptr) {
  Contacts& ct = st.contacts;
  const double dt = m.dt, t1 = t0 + dt;
  const int q = next(ct);
  core::parallel_for(c.events.size(), m.threads, [&](std::size_t e) {
    detail::Event& ev = c.events[e];
    const std::size_t k = static_cast<std::size_t>(ev.k);
    const Geometry g = state_geometry(m, st, c, x1, vr, t1, k);
    ct.rec[k].overlap[q] = g.overlap;
    ct.rec[k].force[q] = 0.0;
    c.F[k] = Vec3{};
    const bool on =
        ev.kind == detail::Event::Begin || ev.kind == detail::Event::Retouch || ev.kind == detail::Event::Engage;
    if (on) {
      const double P = L::force(m, ct, k, g, dt - ev.h0());
      if (P <= 0.0 && ct.rec[k].no_tension) {
        ev.cut = true;
      } else {
        ct.rec[k].force[q] = P;
        c.F[k] = g.e * P;
      }
    }
    if constexpr (Rot) {
      // friction from where the contact begins acting (a begin's spring starts there); a release
      // lets go of the force it had at the step's start
      const Partners pp = state_partners(m, st, vs ? *vs : vr, c.w1, t1, k, g);
      double* half = friction_half(m, ct, k, q);
      tangent_none(m, c.tangent[k], half);
      if (on && !ev.cut)
        ev.work += tangent_state(m, ct, k, g, ct.rec[k].force[q], pp, dt - ev.from, c.tangent[k], half);
      else if (ev.active0 && release_work)
        ev.work += tangent_release_work(m, ct, k, g, pp, dt);
    }
  });
}

}  // namespace fracdem::contact
