#include "simulation/population.hpp"
#include "contact/table.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "contact/geometry.hpp"
#include "contact/state_geometry.hpp"
#include "core/exact_sum.hpp"
#include "core/parallel.hpp"
#include "core/permute.hpp"
#include "fmt/core.h"
#include "fracdem/simulation.hpp"
#include "model/build.hpp"
#include "neighbor/order.hpp"
#include "simulation/cache.hpp"

namespace fracdem::population {

// A counter-based generator: the u-th uniform of draw `key` for seed `seed`, in [0, 1). Stateless,
// so a resumed run draws exactly what an uninterrupted one would (SplitMix64's finaliser).
double uniform(std::uint64_t seed, std::uint64_t key, std::uint64_t u) {
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ull * (key * 8 + u + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-53;
}

namespace {

// every per-particle array of the State in the order `from` (from[k]: the old index of place k):
// a permutation of all of them in place, cycle by cycle, or (fewer places) the particles kept, in
// their order (no second copy of any array: it would stay as scratch, 44 bytes per particle)
void permute(State& st, Scratch& s, const std::vector<std::int32_t>& from) {
  Particles& P = st.particles;
  const std::size_t n = from.size();
  if (n < P.size()) {
    P.each_array([&](auto& a) {
      for (std::size_t k = 0; k < n; ++k) a[k] = a[from[k]];  // (from rises: nothing is read once overwritten)
      a.resize(n);
    });
    return;
  }
  P.each_array([&](auto& a) { core::permute(a, from, s.done); });
}

// contacts follow their particles: where[old] is the new index (a pair stays oriented by id)
void remap_contacts(Contacts& ct, const std::vector<std::int32_t>& where) {
  for (std::size_t k = 0; k < ct.capacity(); ++k) {
    if (!ct.is_live(k)) continue;
    ct.i[k] = where[ct.i[k]];
    if (ct.j[k] >= 0) ct.j[k] = where[ct.j[k]];
  }
}

}  // namespace

namespace {
bool hit(const neighbor::Box& box, const Vec3& x, double r, const Vec3& y, double ry) {
  const Vec3 d = box.separation(x, y);
  const double s = r + ry;
  return dot(d, d) < s * s;
}
}  // namespace

bool Placement::on_particle(const Vec3& x, double r) const {
  const Particles& P = st.particles;
  if (grid) {
    const int c0[3] = {grid->coord(x, 0), grid->coord(x, 1), grid->coord(x, 2)};
    std::int32_t cells[27];
    const int nc = grid->stencil(c0, cells, x);
    for (int q = 0; q < nc; ++q)
      for (std::int32_t s = grid->start(cells[q]); s < grid->start(cells[q] + 1); ++s) {
        const std::int32_t j = grid->order()[s];
        if (hit(box, x, r, P.x[j], P.radius[j])) return true;
      }
  } else {
    for (std::size_t j = 0; j < P.size(); ++j)
      if (hit(box, x, r, P.x[j], P.radius[j])) return true;
  }
  return false;
}

bool Placement::overlaps(const Vec3& x, double r) const { return on_placed_or_wall(x, r) || on_particle(x, r); }

bool Placement::on_placed_or_wall(const Vec3& x, double r) const {
  for (const auto& [y, ry] : extra)
    if (hit(box, x, r, y, ry)) return true;
  for (std::size_t w = 0; w < m.walls.size(); ++w)
    if (contact::wall_overlap(m.walls[w], contact::wall_pose(m, st, w, st.time), r, x) > 0.0) return true;
  return false;
}

std::int32_t append(const Model& m, State& st, const Vec3& x, const Vec3& v, double r, double mass,
                    std::int32_t material, Carried& carried) {
  const std::int32_t i = st.particles.push_back(x, v, r, mass, material, st.next_id++);
  st.index_of_id.push_back(i);
  if (st.particles.rotating) st.particles.inv_inertia[i] = 1.0 / model::solid_inertia(m.dim, mass, r);
  // its force now: external only (it touches nothing)
  Vec3 f = m.gravity * mass;
  for (const auto& b : m.body_forces)
    if (b.particles.empty() ||
        std::find(b.particles.begin(), b.particles.end(), st.particles.id[i]) != b.particles.end())
      f += b.at(st.time);
  st.particles.f[i] = f;
  carried.inserted_kinetic += 0.5 * mass * dot(v, v);
  if (st.cache) st.cache->contact.ready = false;
  return i;
}

void remove(const Model& m, State& st, detail::Cache& c, const std::vector<std::uint8_t>& flag) {
  Particles& P = st.particles;
  Contacts& ct = st.contacts;
  // their contacts end now (released ones at their located end), in the order of their pairs' ids
  // (a pair is oriented by id: i's is the smaller; a wall's code is negative); in a split run the
  // owner of i logs and counts one (a ghost flagged goes too: its owner counts it)
  const auto pair = [&](std::int32_t k) {
    return std::pair(P.id[ct.i[k]], ct.j[k] >= 0 ? P.id[ct.j[k]] : std::int64_t{ct.j[k]});
  };
  std::vector<std::int32_t> ending;
  for (std::size_t k = 0; k < ct.capacity(); ++k)
    if (ct.is_live(k) && st.owns(ct.i[k]) && (flag[ct.i[k]] || (ct.j[k] >= 0 && flag[ct.j[k]])))
      ending.push_back(static_cast<std::int32_t>(k));
  std::sort(ending.begin(), ending.end(), [&](std::int32_t x, std::int32_t y) { return pair(x) < pair(y); });
  for (const auto k : ending) {
    const auto [a, b] = pair(k);
    const double end = ct.touching(k) ? st.time : ct.t_end[k];
    st.events.push_back({ContactEvent::Type::End, a, b, end, ct.largest_overlap(k), ct.t_begin[k]});
    ++st.contacts_ended;
    contact::Table(ct).release(k);
  }
  Carried& carried = c.population.carried;  // (their shares of the work integrals stay)
  std::size_t ghosts = 0;
  for (std::size_t i = 0; i < P.size(); ++i)
    if (flag[i] && !st.owns(static_cast<std::int32_t>(i))) {
      ++ghosts;
    } else if (flag[i]) {
      carried.removed_kinetic += P.kinetic(i);
      carried.contact_work += P.contact_work[i], carried.external_work += P.external_work[i];
      ++st.particles_removed;
    }
  take_out(st, c, flag);
  st.ghosts -= ghosts;
  (void)m;
}

void sort(const Model& m, State& st, detail::Cache& c) {
  Particles& P = st.particles;
  if (P.size() < 2) return;
  double rmax = 0.0;
  for (double r : P.radius) rmax = std::max(rmax, r);
  const neighbor::Box box = neighbor::Box::of(m);
  Scratch& s = c.population;
  neighbor::spatial_order(box, P.x, 2.0 * rmax + m.skin, c.contact.list.cells(), s.keys, s.from);
  reorder(st, c, s.from);
}

void take_out(State& st, detail::Cache& c, const std::vector<std::uint8_t>& flag) {
  Particles& P = st.particles;
  Contacts& ct = st.contacts;
  for (std::size_t k = 0; k < ct.capacity(); ++k)
    if (ct.is_live(k) && (flag[ct.i[k]] || (ct.j[k] >= 0 && flag[ct.j[k]])))
      contact::Table(ct).release(static_cast<std::int32_t>(k));
  // the rest keep their order
  Scratch& s = c.population;
  s.from.clear();
  s.where.assign(P.size(), -1);
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (flag[i]) continue;
    s.where[i] = static_cast<std::int32_t>(s.from.size());
    s.from.push_back(static_cast<std::int32_t>(i));
  }
  permute(st, s, s.from);
  remap_contacts(ct, s.where);
  st.reindex();
  c.contact.ready = false;
}

void reorder(State& st, detail::Cache& c, const std::vector<std::int32_t>& from) {
  Scratch& s = c.population;
  s.where.resize(from.size());
  for (std::size_t k = 0; k < from.size(); ++k) s.where[from[k]] = static_cast<std::int32_t>(k);
  permute(st, s, from);
  remap_contacts(st.contacts, s.where);
  st.reindex();
  c.contact.ready = false;
}

namespace {
// the first axis on which x lies outside a bounded domain's non-periodic extent, or -1
int outside_axis(const Model& m, const Vec3& x) {
  for (int k = 0; k < m.dim; ++k)
    if (!m.domain.periodic[k] && !(x[k] >= m.domain.lower[k] && x[k] <= m.domain.upper[k])) return k;
  return -1;
}

// whether the domain has a side a particle can leave through
bool fenced(const Model& m) {
  return m.domain.bounded &&
         !(m.domain.periodic[0] && (m.dim < 2 || m.domain.periodic[1]) && (m.dim < 3 || m.domain.periodic[2]));
}

// The particles inserter r has due: the k-th is due at start + k / rate; its a-th try at a place is
// a counter-based draw, taken if it overlaps no particle, no wall and none placed before it now.
// Whether a try overlaps a particle is asked in blocks of tries where the particles are shared
// between processes (every one answers for its own; all then place the same particles).
void insert_round(const Model& m, State& st, detail::Cache& c, std::size_t r) {
  const Inserter& in = m.inserters[r];
  std::int64_t& done = st.inserted[r];
  const double tol = 1e-9 * m.dt;
  if (done >= in.count || in.due(done) > st.time + tol) return;
  const Particles& P = st.particles;
  Scratch& s = c.population;
  const bool split = static_cast<bool>(s.split.any);
  // the grid over the particles there are now, and the ones placed in this round beside it
  double rmax = in.radius_max;
  for (double rr : P.radius) rmax = std::max(rmax, rr);
  const neighbor::Box box = neighbor::Box::of(m).at(st.time);
  neighbor::Grid& grid = c.contact.list.cells();
  grid.build(box, P.x, 2.0 * rmax);
  Placement place{m, st, box, &grid, {}};
  std::int64_t last = done;  // the particles due now: [done, last)
  while (last < in.count && in.due(last) <= st.time + tol) ++last;
  const auto radius_of = [&](std::int64_t k) {
    return in.radius_min + (in.radius_max - in.radius_min) * uniform(in.seed, static_cast<std::uint64_t>(k), 7);
  };
  const auto place_of = [&](std::int64_t k, int a, double radius) {
    Vec3 x;
    for (int q = 0; q < m.dim; ++q) {
      const double lo = in.lower[q] + radius, hi = in.upper[q] - radius;
      x[q] = lo + (hi - lo) * uniform(in.seed ^ (0x51ed27ull * (static_cast<std::uint64_t>(a) + 1)),
                                      static_cast<std::uint64_t>(k), static_cast<std::uint64_t>(q));
    }
    return box.wrap(x);
  };
  // split: per try of the particles due, 0 unknown, 1 free, 2 on a particle
  const auto n_tries = static_cast<std::size_t>(in.attempts);
  if (split) s.tries.assign(static_cast<std::size_t>(last - done) * n_tries, 0);
  const std::int64_t first = done;
  const auto on_particle = [&](std::int64_t k, int a, const Vec3& x, double radius) {
    if (!split) return place.on_particle(x, radius);
    const auto at = [&](std::int64_t q, int b) -> std::uint8_t& {
      return s.tries[static_cast<std::size_t>(q - first) * n_tries + static_cast<std::size_t>(b)];
    };
    if (at(k, a) == 0) {
      // ask for this try and the next ones, and the first ones of the particles after it
      constexpr int kBlock = 8;
      s.asked.clear();
      for (std::int64_t q = k; q < last; ++q)
        for (int b = q == k ? a : 0; b < std::min(in.attempts, (q == k ? a : 0) + kBlock); ++b)
          if (at(q, b) == 0) s.asked.emplace_back(q, b);
      s.hit.resize(s.asked.size());
      for (std::size_t t = 0; t < s.asked.size(); ++t) {
        const auto [q, b] = s.asked[t];
        const double rq = radius_of(q);
        s.hit[t] = place.on_particle(place_of(q, b, rq), rq) ? 1 : 0;
      }
      s.split.any(s.hit);
      for (std::size_t t = 0; t < s.asked.size(); ++t) at(s.asked[t].first, s.asked[t].second) = s.hit[t] ? 2 : 1;
    }
    return at(k, a) == 2;
  };
  while (done < last) {
    const double radius = radius_of(done);
    bool placed = false;
    for (int a = 0; a < in.attempts && !placed; ++a) {
      const Vec3 x = place_of(done, a, radius);
      if (place.on_placed_or_wall(x, radius) || on_particle(done, a, x, radius)) continue;
      place.extra.emplace_back(x, radius);
      placed = true;
    }
    if (!placed) break;  // no room now: this particle and the ones after it wait for the next step
    ++done;
  }
  // append after the search: the grid refers to the particles as they were (a split run's
  // processes each keep the ones in their bricks; every one counts them all)
  for (const auto& [x, radius] : place.extra) {
    if (split && !s.split.keeps(x)) {
      ++st.next_id;
      st.index_of_id.push_back(-1);
      continue;
    }
    const double mass = in.mass > 0.0 ? in.mass : model::sphere_mass(radius, in.density);
    append(m, st, x, in.velocity, radius, mass, in.material, s.carried);
  }
}

}  // namespace

void remove_due(const Model& m, State& st, detail::Cache& c) {
  Particles& P = st.particles;
  // removal behind planes, and (domain.outside: remove) outside the domain
  const bool drop_outside = fenced(m) && m.domain.outside == Outside::Remove;
  if (m.removers.empty() && !drop_outside) return;
  std::vector<std::uint8_t>& removed = c.population.removed;
  removed.assign(P.size(), 0);
  bool any = false;
  for (std::size_t i = 0; i < P.size(); ++i) {
    for (const auto& r : m.removers)
      if (dot(P.x[i] - r.point, r.normal) < 0.0) removed[i] = 1, any = true;
    if (drop_outside && outside_axis(m, P.x[i]) >= 0) removed[i] = 1, any = true;
  }
  if (any) remove(m, st, c, removed);
}

void check_outside(const Model& m, const State& st) {
  if (!fenced(m) || m.domain.outside != Outside::Stop) return;
  const Particles& P = st.particles;
  // every step: first whether any particle is outside, in one pass without branches (periodic
  // axes get an infinite extent; a non-finite coordinate counts as outside)
  double lo[3], hi[3];
  for (int k = 0; k < 3; ++k) {
    const bool fence = k < m.dim && !m.domain.periodic[k];
    lo[k] = fence ? m.domain.lower[k] : -HUGE_VAL, hi[k] = fence ? m.domain.upper[k] : HUGE_VAL;
  }
  const Vec3* x = P.x.data();
  const bool any = core::parallel_any(st.owned(), m.threads, [&](std::size_t i) {
    return int{!((x[i].x >= lo[0]) & (x[i].x <= hi[0]) & (x[i].y >= lo[1]) & (x[i].y <= hi[1]) & (x[i].z >= lo[2]) &
                 (x[i].z <= hi[2]))};
  });
  if (!any) return;
  // the one named is the smallest id outside: where the particles sit in memory does not show
  std::int32_t out = -1;
  for (std::size_t i = 0; i < st.owned(); ++i)
    if (outside_axis(m, P.x[i]) >= 0 && (out < 0 || P.id[i] < P.id[out])) [[unlikely]]
      out = static_cast<std::int32_t>(i);
  if (out < 0) return;
  const auto i = static_cast<std::size_t>(out);
  const int k = outside_axis(m, P.x[i]);
  static constexpr const char* kAxis[] = {"x", "y", "z"};
  throw LeftDomainError(
      fmt::format("particle {} left the domain at t = {:.9g} s: {} = {:.9g} m is outside [{:.9g}, {:.9g}] (add a "
                  "wall, make the axis periodic, or set domain.outside: remove to let particles leave)",
                  P.id[i], st.time, kAxis[k], P.x[i][k], m.domain.lower[k], m.domain.upper[k]),
      P.id[i]);
}

void insert_due(const Model& m, State& st, detail::Cache& c) {
  const std::size_t before = st.particles.size();
  for (std::size_t r = 0; r < m.inserters.size(); ++r) insert_round(m, st, c, r);
  // (a split run's ghosts stay after the particles it owns: the newcomers go before them)
  const std::size_t added = st.particles.size() - before;
  if (added == 0 || st.ghosts == 0) return;
  std::vector<std::int32_t>& from = c.population.from;
  from.resize(st.particles.size());
  const std::size_t owned = before - st.ghosts;
  for (std::size_t k = 0; k < from.size(); ++k) {
    const std::size_t old = k < owned ? k : k < owned + added ? before + (k - owned) : k - added;
    from[k] = static_cast<std::int32_t>(old);
  }
  reorder(st, c, from);
}

void settle(State& st, Carried& carried) {
  if (!carried.removed_kinetic.empty()) st.removed_kinetic += carried.removed_kinetic.value();
  if (!carried.contact_work.empty()) st.contact_work += carried.contact_work.value();
  if (!carried.external_work.empty()) st.external_work += carried.external_work.value();
  if (!carried.inserted_kinetic.empty()) st.inserted_kinetic += carried.inserted_kinetic.value();
  carried = {};
}

void after_step(const Model& m, State& st, detail::Cache& c) {
  remove_due(m, st, c);
  settle(st, c.population.carried);
  check_outside(m, st);
  insert_due(m, st, c);
  settle(st, c.population.carried);
  // (a State with ghosts keeps its order: its owned particles are sorted when the split is redone)
  if (m.sort_every > 0 && st.step % m.sort_every == 0 && st.ghosts == 0) sort(m, st, c);
}

}  // namespace fracdem::population

namespace fracdem {

std::int64_t insert_particle(const Model& m, State& st, const NewParticle& p) {
  const auto bad = [](const std::string& what) { throw std::invalid_argument("insert_particle: " + what); };
  if (p.material < 0 || static_cast<std::size_t>(p.material) >= m.material_names.size())
    bad(fmt::format("no material {} (the model has {})", p.material, m.material_names.size()));
  if (!(p.radius > 0.0 && std::isfinite(p.radius))) bad(fmt::format("radius must be positive (m), got {}", p.radius));
  double mass = 0.0;
  if (p.mass) {
    mass = *p.mass;
  } else if (m.material_density[p.material] > 0.0) {
    mass = model::sphere_mass(p.radius, m.material_density[p.material]);
  } else {
    bad(fmt::format("no mass, and material '{}' has no density", m.material_names[p.material]));
  }
  if (!(mass > 0.0 && std::isfinite(mass))) bad(fmt::format("mass must be positive (kg), got {}", mass));
  for (int k = 0; k < 3; ++k) {
    if (!std::isfinite(p.position[k]) || !std::isfinite(p.velocity[k])) bad("position and velocity must be finite");
    if (k >= m.dim && (p.position[k] != 0.0 || p.velocity[k] != 0.0))
      bad(fmt::format("a component beyond dimension {} is not zero", m.dim));
  }
  // what the model was sized for at compile (by the scenario's particles and inserters)
  if (!(m.skin > 0.0))
    bad("the model has no neighbour skin: its scenario has no particle and no inserter to size one by; give "
        "neighbor.skin (m) in the scenario");
  if (const double travel = norm(p.velocity) * m.dt; travel > 0.5 * m.skin)
    bad(
        fmt::format("at {} m/s it would move {} m in one step, more than half the neighbour skin ({} m): contacts "
                    "could be missed (a lower speed, a smaller step or a larger neighbor.skin)",
                    norm(p.velocity), travel, 0.5 * m.skin));
  for (std::size_t w = 0; w < m.walls.size(); ++w)
    if (m.walls[w].mesh && 2.0 * p.radius + m.skin > m.walls[w].reach)
      bad(
          fmt::format("a radius of {} m is beyond what mesh wall {} is searched for (radii up to {} m: the "
                      "scenario's largest)",
                      p.radius, w, 0.5 * (m.walls[w].reach - m.skin)));
  const neighbor::Box box = neighbor::Box::of(m).at(st.time);
  Vec3 v = p.velocity;
  const Vec3 x = box.wrap(p.position, &v);
  for (int k = 0; k < m.dim && m.domain.bounded; ++k)
    if (!m.domain.periodic[k] && (x[k] < m.domain.lower[k] || x[k] > m.domain.upper[k]))
      bad(fmt::format("the position is outside the domain on axis {}", k));
  double rmax = p.radius;
  for (double r : st.particles.radius) rmax = std::max(rmax, r);
  const double cutoff = 2.0 * rmax + m.skin;
  for (int k = 0; k < m.dim; ++k)
    if (m.domain.periodic[k] && box.len[k] < 2.0 * cutoff)
      bad(fmt::format("periodic axis {} is too short for a particle of radius {} m", k, p.radius));
  const population::Placement place{m, st, box, nullptr, {}};
  if (place.overlaps(x, p.radius)) bad("the particle would overlap a particle or a wall");
  population::Carried carried;
  const std::int32_t i = population::append(m, st, x, v, p.radius, mass, p.material, carried);
  population::settle(st, carried);
  return st.particles.id[i];
}

bool insertion_room(const Model& m, const State& st, std::size_t k, int tries) {
  const Inserter& in = m.inserters.at(k);
  const neighbor::Box box = neighbor::Box::of(m).at(st.time);
  double rmax = in.radius_min;
  for (const double r : st.particles.radius) rmax = std::max(rmax, r);
  neighbor::Grid grid;
  grid.build(box, st.particles.x, 2.0 * rmax);
  const population::Placement place{m, st, box, &grid, {}};
  for (int a = 0; a < tries; ++a) {
    Vec3 x;
    for (int q = 0; q < m.dim; ++q) {
      const double lo = in.lower[q] + in.radius_min, hi = in.upper[q] - in.radius_min;
      // keys above any particle's (the run's own draws are keyed by particle number)
      x[q] = lo + (hi - lo) * population::uniform(in.seed, (std::uint64_t{1} << 60) + static_cast<std::uint64_t>(a),
                                                  static_cast<std::uint64_t>(q));
    }
    if (!place.overlaps(box.wrap(x), in.radius_min)) return true;
  }
  return false;
}

bool remove_particle(const Model& m, State& st, std::int64_t id) {
  const std::int32_t i = st.index_of(id);
  if (i < 0) return false;
  if (!st.cache) st.cache.renew();
  std::vector<std::uint8_t> flag(st.particles.size(), 0);
  flag[i] = 1;
  population::remove(m, st, *st.cache, flag);
  population::settle(st, st.cache->population.carried);
  return true;
}

}  // namespace fracdem
