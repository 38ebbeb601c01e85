// set_particles(): particles moved or given new velocities between steps, from a driver (the
// Python module's setters). Only particles out of every contact: a contact's state (its overlap's
// history, its friction spring) describes the motion it saw, which a jump would contradict.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "contact/geometry.hpp"
#include "contact/state_geometry.hpp"
#include "fmt/format.h"
#include "fracdem/simulation.hpp"
#include "neighbor/box.hpp"
#include "neighbor/grid.hpp"
#include "simulation/cache.hpp"

namespace fracdem {

namespace {

[[noreturn]] void bad(std::int64_t id, const std::string& what) {
  throw std::invalid_argument(fmt::format("particle {}: {}", id, what));
}

void check_vector(const Model& m, std::int64_t id, const Vec3& a, const char* what) {
  for (int k = 0; k < 3; ++k) {
    if (!std::isfinite(a[k])) bad(id, fmt::format("its {} must be finite", what));
    if (k >= m.dim && a[k] != 0.0) bad(id, fmt::format("its {} has a component beyond dimension {}", what, m.dim));
  }
}

// the first particle among `rows` that overlaps another particle or a wall at positions x
void check_room(const Model& m, const State& st, const neighbor::Box& box, const std::vector<Vec3>& x,
                const std::vector<std::int32_t>& rows) {
  const Particles& P = st.particles;
  double rmax = 0.0;
  for (const double r : P.radius) rmax = std::max(rmax, r);
  neighbor::Grid grid;
  grid.build(box, x, 2.0 * rmax);
  for (const std::int32_t i : rows) {
    const int c0[3] = {grid.coord(x[i], 0), grid.coord(x[i], 1), grid.coord(x[i], 2)};
    std::int32_t cells[27];
    const int nc = grid.stencil(c0, cells, x[i]);
    for (int q = 0; q < nc; ++q)
      for (std::int32_t s = grid.start(cells[q]); s < grid.start(cells[q] + 1); ++s) {
        const std::int32_t j = grid.order()[s];
        const Vec3 d = box.separation(x[i], x[j]);
        const double sum = P.radius[i] + P.radius[j];
        if (j != i && dot(d, d) < sum * sum)
          bad(P.id[i], fmt::format("at its new position it would overlap particle {}", P.id[j]));
      }
    for (std::size_t w = 0; w < m.walls.size(); ++w)
      if (contact::wall_overlap(m.walls[w], contact::wall_pose(m, st, w, st.time), P.radius[i], x[i]) > 0.0)
        bad(P.id[i], fmt::format("at its new position it would overlap wall {}", w));
  }
}

}  // namespace

void set_particles(const Model& m, State& st, const std::vector<std::int64_t>& ids, const std::vector<Vec3>* positions,
                   const std::vector<Vec3>* velocities) {
  Particles& P = st.particles;
  if ((positions && positions->size() != ids.size()) || (velocities && velocities->size() != ids.size()))
    throw std::invalid_argument(
        fmt::format("set_particles: {} ids but {} values", ids.size(),
                    positions && positions->size() != ids.size() ? positions->size() : velocities->size()));
  if (st.ghosts > 0) throw std::invalid_argument("set_particles: not in a run split between processes");
  std::vector<std::uint8_t> mark(P.size(), 0);  // 1: in a contact; 2: given already
  const Contacts& ct = st.contacts;
  for (std::size_t k = 0; k < ct.capacity(); ++k)
    if (ct.is_live(k)) {
      mark[ct.i[k]] = 1;
      if (ct.j[k] >= 0) mark[ct.j[k]] = 1;
    }
  const neighbor::Box box = neighbor::Box::of(m).at(st.time);
  std::vector<std::int32_t> rows(ids.size());
  std::vector<Vec3> x, v = P.v;
  if (positions) x = P.x;
  for (std::size_t q = 0; q < ids.size(); ++q) {
    const std::int32_t i = st.index_of(ids[q]);
    if (i < 0 || !st.owns(i)) bad(ids[q], "not in the run");
    if (mark[i] == 2) bad(ids[q], "given twice");
    if (mark[i] == 1)
      bad(ids[q],
          "it is in a contact (touching, or its contact's memory still held): a contact's history would "
          "contradict the jump; set particles that touch nothing");
    mark[i] = 2;
    rows[q] = i;
    if (velocities) {
      check_vector(m, ids[q], (*velocities)[q], "velocity");
      v[i] = (*velocities)[q];
      if (const double travel = norm(v[i]) * m.dt; travel > 0.5 * m.skin)
        bad(ids[q], fmt::format("at {} m/s it would move {} m in one step, more than half the neighbour skin ({} m): "
                                "contacts could be missed (a lower speed, a smaller step or a larger neighbor.skin)",
                                norm(v[i]), travel, 0.5 * m.skin));
    }
    if (positions) {
      check_vector(m, ids[q], (*positions)[q], "position");
      x[i] = box.wrap((*positions)[q], &v[i]);
      for (int k = 0; k < m.dim && m.domain.bounded; ++k)
        if (!m.domain.periodic[k] && (x[i][k] < m.domain.lower[k] || x[i][k] > m.domain.upper[k]))
          bad(ids[q], fmt::format("its new position is outside the domain on axis {}", k));
    }
  }
  if (positions) check_room(m, st, box, x, rows);
  // the kinetic energy the new velocities bring counts as carried in (the balance stays closed)
  double gained = 0.0;
  for (const std::int32_t i : rows) gained += 0.5 * P.mass[i] * (dot(v[i], v[i]) - dot(P.v[i], P.v[i]));
  st.inserted_kinetic += gained;
  P.v.swap(v);
  if (positions) P.x.swap(x);
  // positions moved: the neighbour list and the walls' slots are rebuilt from the State
  if (st.cache) st.cache->contact.ready = false;
}

}  // namespace fracdem
