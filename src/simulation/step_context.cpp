#include "simulation/step_context.hpp"

#include "core/parallel.hpp"

#include <algorithm>
#include <cmath>

#include "fmt/core.h"
#include "fracdem/simulation.hpp"

namespace fracdem::detail {
namespace {

// 4-point Gauss-Legendre on [-1, 1]: exact for polynomials of degree 7
constexpr double kGaussX[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563, 0.8611363115940526};
constexpr double kGaussW[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461, 0.3478548451374538};

Contact make_contact(const Model& m, ContactTable& table, std::int32_t i, std::int32_t j, double t_begin) {
  Contact c;
  c.i = i, c.j = j;
  c.law = j >= 0 ? m.law_between(i, j) : m.law_with_wall(i, wall_of(j));
  const Interaction& in = m.interactions[c.law];
  const auto co = in.coefficients(effective_mass(m, i, j));
  c.coef[0] = co[0], c.coef[1] = co[1];
  c.t_begin = t_begin;
  if (in.kind == laws::Kind::Fractional) {
    c.history = table.allocate_history();
    in.caputo->begin(table.histories[c.history], 0.0);  // delta(t*) = 0
  }
  return c;
}

}  // namespace

Vec3 Path::displacement(std::size_t i, double s) const {
  if (kind == Kind::Quadratic) return (*v0)[i] * s + (*a0)[i] * (0.5 * s * s);
  const double t = s / dt, t2 = t * t, t3 = t2 * t;
  const double h10 = t3 - 2.0 * t2 + t, h01 = -2.0 * t3 + 3.0 * t2, h11 = t3 - t2;
  return (*v0)[i] * (h10 * dt) + ((*x1)[i] - (*x0)[i]) * h01 + (*v1)[i] * (h11 * dt);
}

Vec3 Path::velocity(std::size_t i, double s) const {
  if (kind == Kind::Quadratic) return (*v0)[i] + (*a0)[i] * s;
  const double t = s / dt, t2 = t * t;
  const double d10 = 3.0 * t2 - 4.0 * t + 1.0, d01 = (-6.0 * t2 + 6.0 * t) / dt, d11 = 3.0 * t2 - 2.0 * t;
  return (*v0)[i] * d10 + ((*x1)[i] - (*x0)[i]) * d01 + (*v1)[i] * d11;
}

Geometry path_geometry(const Model& m, const Path& p, double t0, const Contact& c, double s) {
  const auto& x0 = *p.x0;
  if (c.j < 0) {
    return wall_geometry(m.walls[wall_of(c.j)], t0 + s, m.radius[c.i], x0[c.i] + p.displacement(c.i, s),
                         p.velocity(c.i, s));
  }
  const Vec3 rel = neighbor::separation(m, x0[c.i], x0[c.j]) + p.displacement(c.j, s) - p.displacement(c.i, s);
  return pair_geometry(m.radius[c.i], m.radius[c.j], rel, p.velocity(c.j, s) - p.velocity(c.i, s));
}

Geometry state_geometry(const Model& m, const std::vector<Vec3>& x, const std::vector<Vec3>& v, double t,
                        const Contact& c) {
  if (c.j < 0) return wall_geometry(m.walls[wall_of(c.j)], t, m.radius[c.i], x[c.i], v[c.i]);
  return pair_geometry(m.radius[c.i], m.radius[c.j], neighbor::separation(m, x[c.i], x[c.j]), v[c.j] - v[c.i]);
}

void begin_step(const Model& m, const State& st, Cache& cache) {
  cache.info.assign(st.contacts.size(), StepInfo{});
  for (std::size_t k = 0; k < st.contacts.size(); ++k) {
    cache.info[k].to = m.dt;
    cache.info[k].active0 = st.contacts.contacts[k].released == Contact::kTouching;
  }
}

void apply_correction(const Model& m, const Contact& c, const Vec3& d_moment, const Vec3& d_impulse, Cache& cache) {
  // the force on the partner is +P e, on particle i it is -P e
  cache.x1[c.i] -= d_moment * m.inv_mass[c.i];
  cache.v1[c.i] -= d_impulse * m.inv_mass[c.i];
  if (c.j >= 0) {
    cache.x1[c.j] += d_moment * m.inv_mass[c.j];
    cache.v1[c.j] += d_impulse * m.inv_mass[c.j];
  }
}

void detect_events(const Model& m, State& st, Cache& cache, const Path& p) {
  const double dt = m.dt, t0 = st.time, eps = m.eps;
  ContactTable& table = st.contacts;
  const auto overlap_at = [&](const Contact& c) {
    return [&](double s) { return path_geometry(m, p, t0, c, s).overlap; };
  };

  // contacts alive at t0: each writes only its own record
  const std::size_t alive = table.size();
  core::parallel_for(alive, m.threads, [&](std::size_t k) {
    Contact& c = table.contacts[k];
    StepInfo& in = cache.info[k];
    const double d1 = path_geometry(m, p, t0, c, dt).overlap;
    if (c.released == Contact::kTouching) {
      if (d1 <= 0.0) {  // the overlap returns to zero inside the step (eq. 13, 15)
        in.to = locate_root(overlap_at(c), 0.0, dt, c.overlap, d1, eps);
        in.event = true;
        c.released = Contact::kOverlap;
        c.t_end = t0 + in.to;
      }
    } else if (c.released == Contact::kOverlap && d1 > 0.0) {
      // touching again before the pair separated by eps: the same contact goes on (no chatter)
      in.from = locate_root(overlap_at(c), 0.0, dt, c.overlap, d1, eps);
      in.event = true;
      c.released = Contact::kTouching;
    } else if (d1 < -eps) {
      in.remove = true;  // separated by more than eps: the end at c.t_end stands
    }
  });

  // new contacts (eq. 12, 14): candidates from the neighbour structure at the step's end
  const auto& x1 = cache.x1;
  const std::vector<neighbor::Pair>* pairs = &cache.pairs;
  if (m.neighbor == NeighborKind::VerletList) {
    cache.list.update(m, x1, m.skin);
    pairs = &cache.list.pairs();
  } else {
    neighbor::cell_pairs(m, x1, 0.0, cache.pairs);
  }
  const auto begin = [&](std::int32_t i, std::int32_t j) {
    Contact probe;
    probe.i = i, probe.j = j;
    const double d0 = path_geometry(m, p, t0, probe, 0.0).overlap;
    const double d1 = path_geometry(m, p, t0, probe, dt).overlap;
    // the history's first interval is [t*, t0 + dt]: keep it a positive length
    const double s = d0 > 0.0 ? 0.0 : std::min(locate_root(overlap_at(probe), 0.0, dt, d0, d1, eps), dt * (1.0 - 1e-9));
    table.add(make_contact(m, table, i, j, t0 + s));
    StepInfo in;
    in.from = in.h0 = s;
    in.to = dt;
    in.fresh = in.event = true;
    cache.info.push_back(in);
    st.events.push_back({ContactEvent::Type::Begin, i, j, t0 + s, 0.0, t0 + s});
    ++st.contacts_begun;
  };
  // the overlap at the step's end first (cheap, in parallel), then the table, in pair order,
  // only for pairs that touch
  const std::size_t np = pairs->size();
  cache.flags.assign(np, 0);
  core::parallel_for(np, m.threads, [&](std::size_t q) {
    const auto& pr = (*pairs)[q];
    const Vec3 d = neighbor::separation(m, x1[pr.i], x1[pr.j]);
    const double r = m.radius[pr.i] + m.radius[pr.j];
    cache.flags[q] = dot(d, d) < r * r;
  });
  for (std::size_t q = 0; q < np; ++q) {
    const auto& pr = (*pairs)[q];
    if (cache.flags[q] && table.find(pr.i, pr.j) < 0) begin(pr.i, pr.j);
  }
  const double t1 = t0 + dt;
  for (std::size_t w = 0; w < m.walls.size(); ++w) {
    const Wall& wl = m.walls[w];
    const Vec3 p1 = wl.point + wl.offset(t1);
    const auto jw = wall_partner(static_cast<std::int32_t>(w));
    const std::size_t n = m.size();
    cache.flags.assign(n, 0);
    core::parallel_for(n, m.threads,
                       [&](std::size_t i) { cache.flags[i] = m.radius[i] - dot(x1[i] - p1, wl.normal) > 0.0; });
    for (std::size_t i = 0; i < n; ++i) {
      const auto ii = static_cast<std::int32_t>(i);
      if (cache.flags[i] && table.find(ii, jw) < 0) begin(ii, jw);
    }
  }
}

void event_quadrature(const Model& m, const State& st, Cache& cache, const Path& p) {
  const double dt = m.dt, t0 = st.time;
  const std::size_t nc = st.contacts.size();
  core::parallel_for(nc, m.threads, [&](std::size_t k) {
    StepInfo& in = cache.info[k];
    if (!in.event) return;
    const Contact& c = st.contacts.contacts[k];
    in.impulse = in.moment = Vec3{};
    in.work = in.wall_work = 0.0;
    const double half = 0.5 * (in.to - in.from), mid = 0.5 * (in.to + in.from);
    for (int q = 0; q < 4; ++q) {
      const double s = mid + half * kGaussX[q], w = half * kGaussW[q];
      const Geometry g = path_geometry(m, p, t0, c, s);
      const double P = law_force(m, st.contacts, c, g, s - in.h0);
      in.impulse += g.e * (w * P);
      in.moment += g.e * (w * (dt - s) * P);
      in.work += w * P * g.rate;
      if (c.j < 0) {
        const Wall& wl = m.walls[wall_of(c.j)];
        in.wall_work += w * P * dot(wl.normal, wl.velocity(t0 + s));
      }
    }
  });
}

std::vector<std::int32_t> end_forces(const Model& m, State& st, Cache& cache, const Path& p, const std::vector<Vec3>& x,
                                     const std::vector<Vec3>& v) {
  const double dt = m.dt, t0 = st.time, t1 = m.start_time + static_cast<double>(st.step + 1) * dt;
  external_forces(m, t1, x, v, cache.fe1);
  cache.f1 = cache.fe1;
  // each contact's force in parallel (its own record only), then the sums in table order
  const std::size_t nc = st.contacts.size();
  cache.cut.assign(nc, 0);
  core::parallel_for(nc, m.threads, [&](std::size_t k) {
    Contact& c = st.contacts.contacts[k];
    StepInfo& in = cache.info[k];
    in.end = state_geometry(m, x, v, t1, c);
    double P = contact_force(m, st.contacts, c, in.end, dt - in.h0);
    if (c.released == Contact::kTouching && m.interactions[c.law].no_tension && P <= 0.0) {
      // no tension (MODEL.md section 6): the contact ends where P reaches zero
      const auto force_at = [&](double s) {
        return law_force(m, st.contacts, c, path_geometry(m, p, t0, c, s), s - in.h0);
      };
      const double pa = in.fresh ? 0.0 : c.force;
      in.to = pa > 0.0 ? locate_root(force_at, in.from, dt, pa, P, 1e-12 * std::abs(pa)) : dt;
      in.event = true;
      c.released = Contact::kTension;
      c.t_end = t0 + in.to;
      cache.cut[k] = 1;
      P = 0.0;
    }
    in.force1 = P;
  });
  std::vector<std::int32_t> released;
  for (std::size_t k = 0; k < nc; ++k) {
    const Contact& c = st.contacts.contacts[k];
    const StepInfo& in = cache.info[k];
    if (cache.cut[k]) released.push_back(static_cast<std::int32_t>(k));
    if (in.force1 != 0.0) {
      cache.f1[c.i] -= in.end.e * in.force1;
      if (c.j >= 0) cache.f1[c.j] += in.end.e * in.force1;
    }
  }
  return released;
}

void finish(const Model& m, State& st, Cache& cache) {
  const double dt = m.dt;
  ContactTable& table = st.contacts;
  // stability, before anything is committed (the check in parallel, the report for the first)
  cache.flags.assign(m.size(), 0);
  core::parallel_for(m.size(), m.threads, [&](std::size_t i) {
    const Vec3 &x = cache.x1[i], &v = cache.v1[i];
    cache.flags[i] = !std::isfinite(x.x + x.y + x.z + v.x + v.y + v.z);
  });
  for (std::size_t i = 0; i < m.size(); ++i) {
    if (cache.flags[i])
      throw UnstableError(fmt::format("particle {} has a non-finite position or velocity at t = {} s (step too large?)",
                                      i, st.time + dt));
  }
  for (std::size_t k = 0; k < table.size(); ++k) {
    const Contact& c = table.contacts[k];
    const double r = c.j >= 0 ? std::min(m.radius[c.i], m.radius[c.j]) : m.radius[c.i];
    if (cache.info[k].end.overlap > m.max_overlap_fraction * r)
      throw UnstableError(
          fmt::format("contact {}-{} overlaps by {} m at t = {} s, more than {} of the radius {} m "
                      "(step too large, or the law too soft for the load)",
                      c.i, c.j < 0 ? "wall:" + m.walls[wall_of(c.j)].name : std::to_string(c.j),
                      cache.info[k].end.overlap, st.time + dt, m.max_overlap_fraction, r));
  }
  // commit every history and law state at t0 + dt (each its own), then the work in table order
  const std::size_t nc = table.size();
  core::parallel_for(nc, m.threads, [&](std::size_t k) {
    Contact& c = table.contacts[k];
    const StepInfo& in = cache.info[k];
    if (c.history >= 0 && dt - in.h0 > 0.0)
      m.interactions[c.law].caputo->commit(table.history_of(c), dt - in.h0, in.end.overlap);
    c.overlap = in.end.overlap;
    c.force = in.force1;
    c.max_overlap = std::max(c.max_overlap, c.overlap);
    c.peak = std::max(c.peak, c.overlap);
  });
  for (std::size_t k = 0; k < nc; ++k) {
    st.contact_work += cache.info[k].work;
    st.external_work += cache.info[k].wall_work;
  }
  // confirmed ends, from the back so that the swap-removal keeps the indices still to visit
  for (std::size_t k = table.size(); k-- > 0;) {
    if (!cache.info[k].remove) continue;
    const Contact& c = table.contacts[k];
    st.events.push_back({ContactEvent::Type::End, c.i, c.j, c.t_end, c.max_overlap, c.t_begin});
    ++st.contacts_ended;
    table.remove(static_cast<std::int32_t>(k));
  }
  const std::size_t n = m.size();
  core::parallel_for(n, m.threads, [&](std::size_t i) { st.x[i] = neighbor::wrap(m, cache.x1[i]); });
  st.v = cache.v1;
  st.f = cache.f1;
  ++st.step;
  st.time = m.start_time + static_cast<double>(st.step) * dt;
}

}  // namespace fracdem::detail
