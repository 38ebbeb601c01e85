#pragma once
// refresh: the end state of the event contacts at the positions their events corrected.
#include <vector>

#include "contact/friction.hpp"
#include "contact/law.hpp"
#include "contact/state_geometry.hpp"
#include "contact/workspace.hpp"
#include "core/parallel.hpp"

namespace fracdem::contact {

/// Whether an event of this kind leaves its contact acting at the step's end (unless refresh cuts it).
inline bool acts_at_end(detail::Event::Kind kind) {
  return kind == detail::Event::Begin || kind == detail::Event::Retouch || kind == detail::Event::Engage;
}

/// The end state of the event contacts at the corrected positions x1 (rate velocities vr): their
/// overlap, and their force (zero once released; a begin or re-touch whose force is not positive
/// under the no-tension rule is released at the step's end). The other contacts of the particles
/// an event moved keep the state classify gave them: the correction is O(dt^2 P/m), and what it
/// would change of their force O(dt^3) per event (docs/model.md measures it).
/// Rot: friction of the event contacts too (a begin's springs from where it begins; `release_work`:
/// the work of a released one's start force, when the integrator does not sample it itself).
template <class L, bool Rot = false>
void refresh(const Model& m, State& st, Workspace& c, const std::vector<Vec3>& x1, const std::vector<Vec3>& vr,
             double t0, bool release_work = true, const std::vector<Vec3>* vs = nullptr) {
  Contacts& ct = st.contacts;
  Scratch& sc = c.pass;
  const double dt = m.dt, t1 = t0 + dt;
  const int q = next(ct);
  core::parallel_for_events(sc.events.size(), m.threads, [&](std::size_t e) {
    detail::Event& ev = sc.events[e];
    const std::size_t k = static_cast<std::size_t>(ev.k);
    const Geometry g = state_geometry(m, st, c, x1, vr, t1, k);
    ct.rec[k].overlap[q] = g.overlap;
    ct.rec[k].force[q] = 0.0;
    sc.F[k] = Vec3{};
    const bool on = acts_at_end(ev.kind);
    if (on) {
      const Force f = L::force(m, ct, k, g, dt - ev.h0());
      if (f.P <= 0.0 && ct.rec[k].no_tension) {
        ev.cut = true;
      } else {
        ct.rec[k].force[q] = f.P;
        sc.F[k] = f.F;
      }
    }
    // the vector overlap's part off the normal is sampled at the step's ends, as friction is: its
    // work over the part of the step it acts (a release: the start's over the step)
    if (m.vector_offset >= 0 && release_work) [[unlikely]] {
      const Partners pp = state_partners(m, st, c, x1, vs ? *vs : vr, Rot ? &c.end.w1 : nullptr, t1, k, g);
      if (on && !ev.cut)
        ev.work += off_normal_work(sc.F[k], ct.rec[k].force[q], committed_off_normal(m, ct, k), g, pp, dt - ev.from);
      else if (ev.active0)
        ev.work += off_normal_work(Vec3{}, 0.0, committed_off_normal(m, ct, k), g, pp, dt);
    }
    if constexpr (Rot) {
      // friction from where the contact begins acting (a begin's spring starts there); a release
      // lets go of the force it had at the step's start
      const Partners pp = state_partners(m, st, c, x1, vs ? *vs : vr, &c.end.w1, t1, k, g);
      double* half = friction_half(m, ct, k, q);
      tangent_none(m, sc.tangent[k], half);
      if (on && !ev.cut) {
        ev.work += tangent_state(m, ct, k, g, ct.rec[k].force[q], pp, dt - ev.from, sc.tangent[k], half);
        // (the off-normal part's work is the quadrature's: only its torques here)
        if (m.vector_offset >= 0) off_normal_torques(sc.F[k], ct.rec[k].force[q], g, pp, sc.tangent[k]);
      } else if (ev.active0 && release_work)
        ev.work += tangent_release_work(m, ct, k, g, pp, dt);
    }
    if (ct.j[k] < 0 && m.walls[wall_of(ct.j[k])].moves() && release_work) [[unlikely]] {
      // a moving wall's work through the force off the normal, sampled as friction's is
      Vec3 f;  // on the wall
      double h = 0.0;
      if (on && !ev.cut) {
        h = dt - ev.from;
        if constexpr (Rot) f += sc.tangent[k].F;
        if (m.vector_offset >= 0) f += sc.F[k] - g.e * ct.rec[k].force[q];
      } else if (ev.active0) {
        h = dt;
        if constexpr (Rot) f += at3(friction_half(m, ct, k, ct.parity) + laws::friction::kFt);
        f += committed_off_normal(m, ct, k);
      }
      ev.wall_work -= 0.5 * h * wall_power(state_wall_contact(m, st, x1, vr, t1, k), f);
    }
  });
}

/// refreshed_normal's vector overlap: the normal part of its force formed again.
[[gnu::noinline]] inline Vec3 refreshed_vector_normal(const Model& m, const State& st, const Workspace& c,
                                                      const std::vector<Vec3>& x1, const std::vector<Vec3>& vr,
                                                      double t1, const detail::Event& ev) {
  if (!acts_at_end(ev.kind) || ev.cut) return Vec3{};
  const auto k = static_cast<std::size_t>(ev.k);
  return state_geometry(m, st, c, x1, vr, t1, k).e * st.contacts.rec[k].force[next(st.contacts)];
}
/// P e at the step's end of event ev's contact as refresh formed it at x1 (rate velocities vr;
/// zero where it does not act): the force refresh wrote for a central law (F = P e), the vector
/// overlap's normal part formed again (the same bits: nothing it reads has changed).
inline Vec3 refreshed_normal(const Model& m, const State& st, const Workspace& c, const std::vector<Vec3>& x1,
                             const std::vector<Vec3>& vr, double t1, const detail::Event& ev) {
  const auto k = static_cast<std::size_t>(ev.k);
  if (m.vector_offset < 0 || m.interactions[st.contacts.rec[k].law].overlap != Overlap::Vector) [[likely]]
    return c.pass.F[k];
  return refreshed_vector_normal(m, st, c, x1, vr, t1, ev);  // (out of line: rare)
}

}  // namespace fracdem::contact
