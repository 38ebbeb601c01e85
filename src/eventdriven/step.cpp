// The event-driven step (docs/model.md, "Event-driven reference"): hard spheres fly freely under
// gravity and collide instantaneously, one collision at a time in time order. Each particle keeps
// its own time (it is moved only when it collides, or at a gathering); predicted collisions wait
// in a heap and go stale when either partner collides first (its collision count changed).
//
// Partners come from a neighbour list built at each gathering with a skin that no pair can close in
// the interval it covers: in the frame falling with gravity every particle flies straight, at no
// more than the bound W of the gathering, so no pair closes by more than 2 W h in an interval h. A
// collision that throws a particle beyond W ends the interval there: the particles are gathered
// again with a new bound. Results do not depend on the thread count (one thread).
#include "eventdriven/step.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include "eventdriven/collision.hpp"
#include "fmt/format.h"
#include "fracdem/simulation.hpp"

namespace fracdem::eventdriven {
namespace {

using detail::Predicted;

// a bound a little above the fastest particle, so that a collision rarely exceeds it
constexpr double kBoundMargin = 1.25;
// a step that takes more collisions than this per particle is stopped: an inelastic collapse
// that the TC rule's time is too short to prevent
constexpr double kMaxCollisionsPerParticle = 1e5;

struct Stepper {
  const Model& m;
  State& st;
  detail::Cache& c;
  Particles& P = st.particles;
  double t0 = st.time;        // the step's start, s
  double s0 = 0.0, s1 = 0.0;  // the interval since the last gathering, s from t0
  double bound = 0.0;         // W, m/s
  double skin_target = 0.0;   // m
  std::int64_t collisions = 0;

  // particle i moved along its parabola to s (from t0); gravity's work with it
  void advance(std::size_t i, double s) {
    const double h = s - c.local_time[i];
    if (h <= 0.0) return;
    const Vec3 dx = P.v[i] * h + m.gravity * (0.5 * h * h);
    P.x[i] += dx;
    P.v[i] += m.gravity * h;
    st.external_work += P.mass[i] * dot(m.gravity, dx);
    c.local_time[i] = s;
  }
  Vec3 position_at(std::size_t j, double s) const {
    const double h = s - c.local_time[j];
    return P.x[j] + P.v[j] * h + m.gravity * (0.5 * h * h);
  }

  void push(double s, std::int32_t i, std::int32_t j) {
    if (!(s <= s1)) return;
    c.heap.push_back({s, i, j, c.collisions[i], j >= 0 ? c.collisions[j] : 0u});
    std::push_heap(c.heap.begin(), c.heap.end(), std::greater<>{});
  }
  void predict_pair(std::int32_t i, std::int32_t j, double s) {
    const Vec3 xi = position_at(i, s), xj = position_at(j, s);
    const Vec3 vi = P.v[i] + m.gravity * (s - c.local_time[i]), vj = P.v[j] + m.gravity * (s - c.local_time[j]);
    const double dt = pair_time(c.box.separation(xi, xj), vj - vi, P.radius[i] + P.radius[j]);
    push(s + dt, std::min(i, j), std::max(i, j));
  }
  void predict_walls(std::int32_t i, double s) {
    const Vec3 x = position_at(i, s), v = P.v[i] + m.gravity * (s - c.local_time[i]);
    for (std::size_t w = 0; w < m.walls.size(); ++w) {
      const Wall& wl = m.walls[w];
      const double h = dot(x - wl.point - wl.offset(t0 + s), wl.normal) - P.radius[i];
      push(s + wall_time(h, dot(v, wl.normal), dot(m.gravity, wl.normal)), i,
           wall_partner(static_cast<std::int32_t>(w)));
    }
  }
  // every collision of i from s on, with its listed partners and the walls
  void predict(std::int32_t i, double s) {
    for (std::int32_t q = c.list.row_begin(i); q < c.list.row_end(i); ++q) predict_pair(i, c.list.partner[q], s);
    predict_walls(i, s);
  }

  // the restitution of a collision at absolute time t: the interaction's, or 1 under the TC rule
  // (Luding and McNamara 1998) where either partner collided less than the contact time ago
  double restitution(std::int32_t law, double t, std::int32_t i, std::int32_t j) const {
    const Interaction& in = m.interactions[law];
    const bool recent = t - P.collided[i] < in.contact_time || (j >= 0 && t - P.collided[j] < in.contact_time);
    return recent ? 1.0 : in.restitution;
  }

  // gather every particle at s, bound their speeds, list the pairs that can meet before s1
  void gather(double s) {
    const std::size_t n = P.size();
    double vmax = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      advance(i, s);
      P.x[i] = c.box.wrap(P.x[i]);
      vmax = std::max(vmax, norm(P.v[i]));
    }
    s0 = s;
    bound = kBoundMargin * vmax;
    s1 = bound > 0.0 ? std::min(m.dt, s + skin_target / (2.0 * bound)) : m.dt;
    const double skin = 2.0 * bound * (s1 - s0) * (1.0 + 1e-9);
    c.list.build(c.box, P.x, P.radius, skin, 1);
    c.list.valid = false;  // (not the soft engine's list: it rebuilds its own)
    c.heap.clear();
    for (std::size_t i = 0; i < n; ++i) {
      const auto ii = static_cast<std::int32_t>(i);
      for (std::int32_t q = c.list.row_upper(i); q < c.list.row_end(i); ++q) predict_pair(ii, c.list.partner[q], s);
      predict_walls(ii, s);
    }
  }

  // the velocity of i in the frame falling with gravity since the gathering is within the bound
  bool within_bound(std::int32_t i, double s) const {
    const Vec3 w = P.v[i] - m.gravity * (s - s0);
    return dot(w, w) <= bound * bound;
  }

  // one collision; false if it ends the interval (a partner left the bound)
  bool collide_at(const Predicted& e) {
    const double t = t0 + e.s;
    advance(e.i, e.s);
    double lost = 0.0;
    std::int32_t law = 0;
    if (e.j >= 0) {
      advance(e.j, e.s);
      const Vec3 d = c.box.separation(P.x[e.i], P.x[e.j]);
      const double dn = norm(d);
      if (!(dn > 0.0)) return true;  // coincident centres: no normal (cannot arise from a valid start)
      const Vec3 nrm = d * (1.0 / dn);
      if (!(dot(P.v[e.j] - P.v[e.i], nrm) < 0.0)) return true;  // grazing, found receding (rounding): no collision
      law = m.law_between(P.material[e.i], P.material[e.j]);
      lost = collide(P.v[e.i], P.v[e.j], P.mass[e.i], P.mass[e.j], nrm, restitution(law, t, e.i, e.j));
    } else {
      const Vec3& nrm = m.walls[wall_of(e.j)].normal;
      if (!(dot(P.v[e.i], nrm) < 0.0)) return true;
      law = m.law_with_wall(P.material[e.i], wall_of(e.j));
      lost = collide_wall(P.v[e.i], P.mass[e.i], nrm, restitution(law, t, e.i, -1));
    }
    ++c.collisions[e.i];
    P.collided[e.i] = t;
    std::int64_t a = P.id[e.i];
    std::int64_t b = e.j;
    if (e.j >= 0) ++c.collisions[e.j], P.collided[e.j] = t, b = P.id[e.j];
    if (b >= 0 && b < a) std::swap(a, b);
    st.contact_work += lost;
    st.events.push_back({ContactEvent::Type::Begin, a, b, t, 0.0, t});
    st.events.push_back({ContactEvent::Type::End, a, b, t, 0.0, t});
    ++st.contacts_begun, ++st.contacts_ended, ++collisions;
    if (!within_bound(e.i, e.s) || (e.j >= 0 && !within_bound(e.j, e.s))) return false;
    predict(e.i, e.s);
    if (e.j >= 0) predict(e.j, e.s);
    return true;
  }

  // the skin: half the mean spacing of the particles (a few partners each, at any density), at
  // least the largest radius
  void choose_skin() {
    const std::size_t n = P.size();
    double rmax = 0.0;
    Vec3 lo{INFINITY, INFINITY, INFINITY}, hi{-INFINITY, -INFINITY, -INFINITY};
    for (std::size_t i = 0; i < n; ++i) {
      rmax = std::max(rmax, P.radius[i]);
      for (int k = 0; k < m.dim; ++k) lo[k] = std::min(lo[k], P.x[i][k]), hi[k] = std::max(hi[k], P.x[i][k]);
    }
    double volume = 1.0;
    for (int k = 0; k < m.dim; ++k)
      volume *= m.domain.bounded ? m.domain.upper[k] - m.domain.lower[k] : hi[k] - lo[k] + 2.0 * rmax;
    const double spacing = std::pow(volume / static_cast<double>(std::max<std::size_t>(n, 1)), 1.0 / m.dim);
    skin_target = std::max(rmax, 0.5 * spacing);
  }

  void run() {
    const std::size_t n = P.size();
    c.local_time.assign(n, 0.0);
    c.collisions.assign(n, 0u);
    choose_skin();
    const double limit = kMaxCollisionsPerParticle * static_cast<double>(std::max<std::size_t>(n, 1));
    double s = 0.0;
    while (true) {
      gather(s);
      bool whole = true;
      while (!c.heap.empty()) {
        std::pop_heap(c.heap.begin(), c.heap.end(), std::greater<>{});
        const Predicted e = c.heap.back();
        c.heap.pop_back();
        if (c.collisions[e.i] != e.ci || (e.j >= 0 && c.collisions[e.j] != e.cj)) continue;  // stale
        if (!collide_at(e)) {
          whole = false, s = e.s;
          break;
        }
        if (static_cast<double>(collisions) > limit)
          throw UnstableError(fmt::format(
              "more than {:g} collisions per particle in the step from t = {} s (at t = {} s): an inelastic collapse. "
              "A longer contact_time (the TC rule's) or a larger restitution prevents it",
              kMaxCollisionsPerParticle, t0, t0 + e.s));
      }
      if (whole) {
        if (s1 >= m.dt) break;
        s = s1;
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      advance(i, m.dt);
      P.x[i] = c.box.wrap(P.x[i]);
      P.f[i] = m.gravity * P.mass[i];
    }
  }
};

}  // namespace

void step(const Model& m, State& st, detail::Cache& c) {
  c.box = neighbor::Box::of(m);
  // a failed step leaves the State as it was
  Particles& P = st.particles;
  c.x1 = P.x, c.v1 = P.v, c.tmp_double = P.collided;
  const double work[2] = {st.contact_work, st.external_work};
  const std::int64_t counts[2] = {st.contacts_begun, st.contacts_ended};
  const std::size_t events = st.events.size();
  try {
    Stepper{m, st, c}.run();
  } catch (const UnstableError&) {
    P.x.swap(c.x1), P.v.swap(c.v1), P.collided.swap(c.tmp_double);
    st.contact_work = work[0], st.external_work = work[1];
    st.contacts_begun = counts[0], st.contacts_ended = counts[1];
    st.events.resize(events);
    throw;
  }
  ++st.step;
  st.time = m.start_time + static_cast<double>(st.step) * m.dt;
}

}  // namespace fracdem::eventdriven
