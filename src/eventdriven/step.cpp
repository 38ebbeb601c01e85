// The event-driven step (docs/model.md, "Event-driven reference"): hard spheres fly freely under
// gravity and collide instantaneously, one collision at a time in time order. Each particle keeps
// its own time (it is moved only when something happens to it); predicted events wait in a heap
// and go stale when either partner's version changes (a collision, a new partner list).
//
// Partners come from bounding spheres (Donev, Torquato and Stillinger 2005): in the frame falling
// with gravity every particle flies straight, and each keeps a reference point it stays within
// skin / 2 of. Two particles whose reference points are more than r_i + r_j + skin apart cannot
// touch, so each lists the others and only those. When a particle reaches its sphere's edge (an
// event like a collision), it takes its position as its new reference and its list is made again
// from the cells around it, the partners' lists with it: the work is local, and no speed bound or
// gathering of all the particles is needed. The lists and predictions are built afresh at each
// step's start, where the falling frame starts again: a step depends on the State alone, so a
// resumed run is the same bits. Results do not depend on the thread count (one thread).
#include "eventdriven/step.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "eventdriven/collision.hpp"
#include "fmt/format.h"
#include "fracdem/simulation.hpp"

namespace fracdem::eventdriven {
namespace {

// the partner code of a particle reaching the edge of its bounding sphere
constexpr std::int32_t kRelist = std::numeric_limits<std::int32_t>::min();
// a step that takes more collisions than this per particle is stopped: an inelastic collapse
// that the TC rule's time is too short to prevent
constexpr double kMaxCollisionsPerParticle = 1e5;

struct Stepper {
  const Model& m;
  State& st;
  Scratch& c;
  Particles& P = st.particles;
  double t0 = st.time;  // the step's start, s
  double skin = 0.0;    // m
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
  // the frame falling with gravity from rest at the step's start: positions and velocities in it
  Vec3 frame(double s) const { return m.gravity * (0.5 * s * s); }
  Vec3 falling_velocity(std::size_t i) const { return P.v[i] - m.gravity * c.local_time[i]; }

  void push(double s, std::int32_t i, std::int32_t j) {
    if (!(s <= m.dt)) return;
    c.heap.push_back({s, i, j, c.version[i], j >= 0 ? c.version[j] : 0u});
    std::push_heap(c.heap.begin(), c.heap.end(), std::greater<>{});
  }
  void predict_pair(std::int32_t i, std::int32_t j, double s) {
    const Vec3 xi = position_at(i, s), xj = position_at(j, s);
    const double dt =
        pair_time(c.box.separation(xi, xj), falling_velocity(j) - falling_velocity(i), P.radius[i] + P.radius[j]);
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
  // when i, flying straight in the falling frame, reaches skin / 2 from its reference point
  void predict_relist(std::int32_t i, double s) {
    const Vec3 d = c.box.separation(c.ref[i], position_at(i, s) - frame(s));
    const Vec3 w = falling_velocity(i);
    const double a = dot(w, w);
    if (!(a > 0.0)) return;
    const double b = dot(d, w), cc = dot(d, d) - 0.25 * skin * skin;
    push(s + std::max(0.0, (-b + std::sqrt(std::max(0.0, b * b - a * cc))) / a), i, kRelist);
  }
  // everything that can happen to i from s on
  void predict(std::int32_t i, double s) {
    for (const std::int32_t j : c.partners[i]) predict_pair(i, j, s);
    predict_walls(i, s);
    predict_relist(i, s);
  }

  std::int64_t cell_of(const Vec3& y) const {
    const auto n = c.cells.dims();
    return (static_cast<std::int64_t>(c.cells.coord(y, 2)) * n[1] + c.cells.coord(y, 1)) * n[0] + c.cells.coord(y, 0);
  }
  bool near(std::int32_t i, std::int32_t j) const {
    const Vec3 d = c.box.separation(c.ref[i], c.ref[j]);
    const double r = P.radius[i] + P.radius[j] + skin;
    return dot(d, d) < r * r;
  }

  // i at the edge of its bounding sphere at s: a new reference point there, new partners
  void relist(std::int32_t i, double s) {
    advance(i, s);
    P.x[i] = c.box.wrap(P.x[i]);
    c.ref[i] = P.x[i] - frame(s);
    const auto cell = static_cast<std::int32_t>(cell_of(c.ref[i]));
    if (cell != c.ref_cell[i]) {
      auto& from = c.members[c.ref_cell[i]];
      if (const auto at = std::find(from.begin(), from.end(), i); at != from.end()) from.erase(at);
      c.members[cell].push_back(i);
      c.ref_cell[i] = cell;
    }
    const auto n = c.cells.dims();
    const int c0[3] = {cell % n[0], cell / n[0] % n[1], cell / n[0] / n[1]};
    std::int32_t cells[27];
    const int nc = c.cells.stencil(c0, cells, Vec3{});  // (no shear here)
    std::vector<std::int32_t>& fresh = c.fresh;
    fresh.clear();
    for (int q = 0; q < nc; ++q)
      for (const std::int32_t j : c.members[cells[q]])
        if (j != i && near(i, j)) fresh.push_back(j);
    std::sort(fresh.begin(), fresh.end());
    // the partners' lists follow (old and new are sorted: a merge)
    std::vector<std::int32_t>& old = c.partners[i];
    std::size_t a = 0, b = 0;
    while (a < old.size() || b < fresh.size()) {
      if (b == fresh.size() || (a < old.size() && old[a] < fresh[b])) {
        auto& l = c.partners[old[a]];
        ++a;
        const auto at = std::lower_bound(l.begin(), l.end(), i);
        if (at != l.end() && *at == i) l.erase(at);  // (always there: the lists are symmetric)
      } else if (a == old.size() || fresh[b] < old[a]) {
        auto& l = c.partners[fresh[b]];
        ++b;
        l.insert(std::lower_bound(l.begin(), l.end(), i), i);
      } else {
        ++a, ++b;
      }
    }
    old.swap(fresh);
    ++c.version[i];  // its predictions are made again, with the new partners
    predict(i, s);
  }

  // the restitution of a collision at absolute time t: the interaction's, or 1 under the TC rule
  // (Luding and McNamara 1998) where either partner collided less than the contact time ago
  double restitution(std::int32_t law, double t, std::int32_t i, std::int32_t j) const {
    const Interaction& in = m.interactions[law];
    const bool recent = t - P.collided[i] < in.contact_time || (j >= 0 && t - P.collided[j] < in.contact_time);
    return recent ? 1.0 : in.restitution;
  }

  void collide_at(const Predicted& e) {
    const double t = t0 + e.s;
    advance(e.i, e.s);
    double lost = 0.0;
    std::int32_t law = 0;
    if (e.j >= 0) {
      advance(e.j, e.s);
      const Vec3 d = c.box.separation(P.x[e.i], P.x[e.j]);
      const double dn = norm(d);
      if (!(dn > 0.0)) return;  // coincident centres: no normal (cannot arise from a valid start)
      const Vec3 nrm = d * (1.0 / dn);
      if (!(dot(P.v[e.j] - P.v[e.i], nrm) < 0.0)) return;  // grazing, found receding (rounding): no collision
      law = m.law_between(P.material[e.i], P.material[e.j]);
      lost = collide(P.v[e.i], P.v[e.j], P.mass[e.i], P.mass[e.j], nrm, restitution(law, t, e.i, e.j));
    } else {
      const Vec3& nrm = m.walls[wall_of(e.j)].normal;
      if (!(dot(P.v[e.i], nrm) < 0.0)) return;
      law = m.law_with_wall(P.material[e.i], wall_of(e.j));
      lost = collide_wall(P.v[e.i], P.mass[e.i], nrm, restitution(law, t, e.i, -1));
    }
    ++c.version[e.i];
    P.collided[e.i] = t;
    std::int64_t a = P.id[e.i];
    std::int64_t b = e.j;
    if (e.j >= 0) ++c.version[e.j], P.collided[e.j] = t, b = P.id[e.j];
    if (b >= 0 && b < a) std::swap(a, b);
    st.contact_work += lost;
    if (st.log_begins) st.events.push_back({ContactEvent::Type::Begin, a, b, t, 0.0, t});
    st.events.push_back({ContactEvent::Type::End, a, b, t, 0.0, t});
    ++st.contacts_begun, ++st.contacts_ended, ++collisions;
    predict(e.i, e.s);
    if (e.j >= 0) predict(e.j, e.s);
  }

  // the skin: 0.3 of the particles' mean spacing, at least the largest radius (the fastest of 0.3,
  // 0.5 and 0.75 in bench-engine's hard-sphere gases, dilute and dense); returns the largest radius
  double choose_skin() {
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
    skin = std::max(rmax, 0.3 * spacing);
    return rmax;
  }

  // every particle's reference point where it is, its cell and partners; every prediction
  void start() {
    const std::size_t n = P.size();
    c.local_time.assign(n, 0.0);
    c.version.assign(n, 0u);
    const double rmax = choose_skin();
    c.ref = P.x;
    c.cells.build(c.box, c.ref, 2.0 * rmax + skin);
    const auto cells = static_cast<std::size_t>(c.cells.cells());
    if (c.members.size() < cells) c.members.resize(cells);
    for (std::size_t q = 0; q < cells; ++q) c.members[q].clear();
    c.ref_cell.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      c.ref_cell[i] = static_cast<std::int32_t>(cell_of(c.ref[i]));
      c.members[c.ref_cell[i]].push_back(static_cast<std::int32_t>(i));
    }
    c.start_pairs.build(c.box, c.ref, P.radius, skin, 1);
    if (c.partners.size() < n) c.partners.resize(n);
    for (std::size_t i = 0; i < n; ++i)
      c.partners[i].assign(c.start_pairs.partner.begin() + c.start_pairs.row_begin(i),
                           c.start_pairs.partner.begin() + c.start_pairs.row_end(i));
    c.heap.clear();
    for (std::size_t i = 0; i < n; ++i) {
      const auto ii = static_cast<std::int32_t>(i);
      for (std::int32_t q = c.start_pairs.row_upper(i); q < c.start_pairs.row_end(i); ++q)
        predict_pair(ii, c.start_pairs.partner[q], 0.0);
      predict_walls(ii, 0.0);
      predict_relist(ii, 0.0);
    }
  }

  void run() {
    const std::size_t n = P.size();
    start();
    const double limit = kMaxCollisionsPerParticle * static_cast<double>(std::max<std::size_t>(n, 1));
    while (!c.heap.empty()) {
      std::pop_heap(c.heap.begin(), c.heap.end(), std::greater<>{});
      const Predicted e = c.heap.back();
      c.heap.pop_back();
      if (c.version[e.i] != e.ci || (e.j >= 0 && c.version[e.j] != e.cj)) continue;  // stale
      if (e.j == kRelist) {
        relist(e.i, e.s);
        continue;
      }
      collide_at(e);
      if (static_cast<double>(collisions) > limit)
        throw UnstableError(fmt::format(
            "more than {:g} collisions per particle in the step from t = {} s (at t = {} s): an inelastic collapse. "
            "A longer contact_time (the TC rule's) or a larger restitution prevents it",
            kMaxCollisionsPerParticle, t0, t0 + e.s));
    }
    for (std::size_t i = 0; i < n; ++i) {
      advance(i, m.dt);
      P.x[i] = c.box.wrap(P.x[i]);
      P.f[i] = m.gravity * P.mass[i];
    }
  }
};

}  // namespace

void step(const Model& m, State& st, Scratch& c) {
  c.box = neighbor::Box::of(m);
  // a failed step leaves the State as it was
  Particles& P = st.particles;
  c.x0 = P.x, c.v0 = P.v, c.collided0 = P.collided;
  const double work[2] = {st.contact_work, st.external_work};
  const std::int64_t counts[2] = {st.contacts_begun, st.contacts_ended};
  const std::size_t events = st.events.size();
  try {
    Stepper{m, st, c}.run();
  } catch (const UnstableError&) {
    P.x.swap(c.x0), P.v.swap(c.v0), P.collided.swap(c.collided0);
    st.contact_work = work[0], st.external_work = work[1];
    st.contacts_begun = counts[0], st.contacts_ended = counts[1];
    st.events.resize(events);
    throw;
  }
  ++st.step;
  st.time = m.start_time + static_cast<double>(st.step) * m.dt;
}

}  // namespace fracdem::eventdriven
