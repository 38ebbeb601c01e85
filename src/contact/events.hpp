#pragma once
// Contact events on the integrator's path (docs/model.md, "Contacts: begin, end"; the paper's Definitions 1-3 and
// Algorithm 1): each begin, end, re-touch and no-tension release is located inside the step to
// the event tolerance, and the event contact's force is integrated over the part of the step it
// really acts (4-point Gauss-Legendre on the path), so that the integrator's own samples of that
// force, taken as if it acted over the whole step, can be replaced: event location matters for
// the impulse as much as for the history's start.
//
// A Path gives every particle's motion over [0, dt] as a polynomial (integrate/path.hpp):
//   Motion single(i), Motion relative(i, j, minimum-image separation at s = 0), x0().
#include <algorithm>
#include <cmath>

#include "contact/geometry.hpp"
#include "contact/law.hpp"
#include "contact/workspace.hpp"
#include "core/parallel.hpp"

namespace fracdem::contact {

/// An interval [a, b] of a function g that changes sign on it, and g at its ends.
struct Bracket {
  double a, b, ga, gb;
};

/// Illinois (modified regula falsi) root of g in the bracket, g(a) g(b) <= 0, to |g| <= tol.
template <class G>
double locate_root(G&& g, Bracket br, double tol) {
  auto [a, b, ga, gb] = br;
  if (std::abs(ga) <= tol) return a;
  if (std::abs(gb) <= tol) return b;
  int side = 0;
  for (int it = 0; it < 200 && b - a > 1e-15 * std::max(std::abs(a), std::abs(b)); ++it) {
    const double s = (a * gb - b * ga) / (gb - ga);
    const double gs = g(s);
    if (std::abs(gs) <= tol) return s;
    if ((gs > 0) == (gb > 0)) {
      b = s, gb = gs;
      if (side == -1) ga *= 0.5;
      side = -1;
    } else {
      a = s, ga = gs;
      if (side == 1) gb *= 0.5;
      side = 1;
    }
  }
  return 0.5 * (a + b);
}

/// Contact k's motion over the step: the pair's relative motion, or the particle's (for a wall).
template <class Path>
auto motion_of(const State& st, const Workspace& c, const Path& p, std::size_t k) {
  const Contacts& ct = st.contacts;
  const std::int32_t i = ct.i[k], j = ct.j[k];
  if (j < 0) return p.single(i);
  const Vec3 &xi = p.x0()[i], &xj = p.x0()[j];
  auto motion = p.relative(i, j, c.box0.separation(xi, xj));
  // through a Lees-Edwards face the image slides: its velocity adds to the relative one (and to
  // nothing else of the cubic, Hermite's or Verlet's)
  if (c.box0.sheared()) [[unlikely]]
    motion.b = c.box0.relative_velocity(xi, xj, motion.b);
  return motion;
}

/// Wall contact k at s on the path (t0 the step's start), from the particle's motion.
template <class M>
WallContact path_wall_contact(const Model& m, const State& st, double t0, std::size_t k, const M& motion, double s) {
  const std::int32_t i = st.contacts.i[k], w = wall_of(st.contacts.j[k]);
  return wall_contact(m.walls[w], walls::pose(m.walls[w], st.walls[w], st.time, t0 + s), st.particles.radius[i],
                      motion.position(s), motion.velocity(s));
}

/// Contact k's geometry at s on the path (t0 the step's start), from its motion.
template <class M>
Geometry path_geometry(const Model& m, const State& st, double t0, std::size_t k, const M& motion, double s) {
  const Contacts& ct = st.contacts;
  const Particles& ps = st.particles;
  const std::int32_t i = ct.i[k], j = ct.j[k];
  if (j < 0) return path_wall_contact(m, st, t0, k, motion, s).g;
  return pair_geometry(ps.radius[i], ps.radius[j], motion.position(s), motion.velocity(s));
}

// 4-point Gauss-Legendre on [-1, 1]: exact for polynomials of degree 7
inline constexpr double kGaussX[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563, 0.8611363115940526};
inline constexpr double kGaussW[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461, 0.3478548451374538};

/// Event e's normal force integrated over [e.from, e.to]: impulse, moment, work, wall work.
template <class L, class M>
void integrate_event(const Model& m, const State& st, const M& motion, double t0, detail::Event& e) {
  const std::size_t k = static_cast<std::size_t>(e.k);
  const Contacts& ct = st.contacts;
  const double dt = m.dt;
  e.impulse = e.moment = Vec3{};
  e.work = e.wall_work = 0.0;
  const double half = 0.5 * (e.to - e.from), mid = 0.5 * (e.to + e.from);
  for (int q = 0; q < 4; ++q) {
    const double s = mid + half * kGaussX[q], w = half * kGaussW[q];
    const std::int32_t wall = wall_of(ct.j[k]);
    const bool moving = wall >= 0 && m.walls[wall].moves();
    const WallContact wc = moving ? path_wall_contact(m, st, t0, k, motion, s) : WallContact{};
    const Geometry g = moving ? wc.g : path_geometry(m, st, t0, k, motion, s);
    // (the normal part: the vector overlap's part off it is sampled at the step's ends, as friction is)
    const double P = L::force(m, ct, k, g, s - e.h0()).P;
    e.impulse += g.e * (w * P);
    e.moment += g.e * (w * (dt - s) * P);
    e.work += w * P * g.rate;
    if (moving) e.wall_work -= w * P * dot(g.e, wc.vw);
  }
}

/// Locate every event of `events` (pass.events) on the path and integrate its force (in parallel: each event
/// writes its own record only).
template <class L, class Path>
void resolve_events(const Model& m, const State& st, const Workspace& c, std::vector<detail::Event>& events,
                    const Path& p, double t0) {
  const Contacts& ct = st.contacts;
  const double dt = m.dt, eps = m.eps;
  core::parallel_for_events(events.size(), m.threads, [&](std::size_t q) {
    detail::Event& e = events[q];
    const std::size_t k = static_cast<std::size_t>(e.k);
    const auto motion = motion_of(st, c, p, k);
    const auto overlap_at = [&](double s) { return path_geometry(m, st, t0, k, motion, s).overlap; };
    const double d1 = overlap_at(dt);
    switch (e.kind) {
      case detail::Event::Begin: {  // the paper's eq. 12, 14
        const double d0 = overlap_at(0.0);
        // the history's first interval is [t*, t0 + dt]: keep it a positive length
        const double s = d0 > 0.0 ? 0.0 : std::min(locate_root(overlap_at, {0.0, dt, d0, d1}, eps), dt * (1.0 - 1e-9));
        e.from = s;
        e.to = dt;
        break;
      }
      case detail::Event::End:  // the paper's eq. 13, 15
        e.from = 0.0;
        e.to = locate_root(overlap_at, {0.0, dt, ct.overlap(k), d1}, eps);
        break;
      case detail::Event::Retouch:
        e.from = locate_root(overlap_at, {0.0, dt, ct.overlap(k), d1}, eps);
        e.to = dt;
        break;
      case detail::Event::Transit: {
        // the deepest point of the path (golden section: the overlap is unimodal over a step
        // short beside the contact), then the roots on either side of it
        const double g = 0.5 * (std::sqrt(5.0) - 1.0);
        double a = 0.0, b = dt, x1 = b - g * (b - a), x2 = a + g * (b - a);
        double f1 = overlap_at(x1), f2 = overlap_at(x2);
        for (int it = 0; it < 60 && b - a > 1e-12 * dt; ++it) {
          if (f1 > f2)
            b = x2, x2 = x1, f2 = f1, x1 = b - g * (b - a), f1 = overlap_at(x1);
          else
            a = x1, x1 = x2, f1 = f2, x2 = a + g * (b - a), f2 = overlap_at(x2);
        }
        const double s = 0.5 * (a + b), peak = overlap_at(s);
        e.peak = peak;
        if (!(peak > 0.0)) {  // the chord touched, the path does not
          e.from = e.to = s;
          e.impulse = e.moment = Vec3{};
          e.work = e.wall_work = 0.0;
          return;
        }
        e.from = std::min(locate_root(overlap_at, {0.0, s, overlap_at(0.0), peak}, eps), s * (1.0 - 1e-9));
        e.to = locate_root(overlap_at, {s, dt, peak, d1}, eps);
        break;
      }
      case detail::Event::Engage: {  // where P turns positive again
        const auto force_at = [&](double s) { return L::force(m, ct, k, path_geometry(m, st, t0, k, motion, s), s).P; };
        const double p0 = force_at(0.0), p1 = force_at(dt);
        e.from = p0 < 0.0 ? locate_root(force_at, {0.0, dt, p0, p1}, 1e-12 * std::abs(p1)) : 0.0;
        e.to = dt;
        break;
      }
      case detail::Event::Tension: {  // where P reaches zero
        const auto force_at = [&](double s) { return L::force(m, ct, k, path_geometry(m, st, t0, k, motion, s), s).P; };
        const double pa = ct.force(k);
        e.from = 0.0;
        e.to = pa > 0.0 ? locate_root(force_at, {0.0, dt, pa, e.work}, 1e-12 * std::abs(pa)) : dt;
        break;
      }
    }
    integrate_event<L>(m, st, motion, t0, e);
  });
}

/// Apply a pair vector d (a moment or an impulse) to contact k's partners: -d / m_i to y[i],
/// +d / m_j to y[j] (a wall takes nothing).
inline void push(const State& st, std::vector<Vec3>& y, std::int32_t k, const Vec3& d) {
  const auto& ps = st.particles;
  const std::int32_t i = st.contacts.i[k], j = st.contacts.j[k];
  y[i] -= d * ps.inv_mass[i];
  if (j >= 0) y[j] += d * ps.inv_mass[j];
}
/// push's part onto the partners with index in [lo, hi) (core::parallel_ranges).
inline void push(const State& st, std::vector<Vec3>& y, std::int32_t k, const Vec3& d, std::size_t lo, std::size_t hi) {
  const auto& ps = st.particles;
  const auto in = [&](std::int32_t p) {
    return p >= 0 && static_cast<std::size_t>(p) >= lo && static_cast<std::size_t>(p) < hi;
  };
  if (const std::int32_t i = st.contacts.i[k]; in(i)) y[i] -= d * ps.inv_mass[i];
  if (const std::int32_t j = st.contacts.j[k]; in(j)) y[j] += d * ps.inv_mass[j];
}

}  // namespace fracdem::contact
