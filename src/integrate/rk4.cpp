// Classical Runge-Kutta (the paper's choice) for x'' = F(x, x', t) / m. Each stage evaluates the
// fractional term from the committed history plus the stage's provisional newest interval
// (docs/model.md, "Integrators, and the default"); histories are committed once, at the step's end. Stages see the
// contacts touching at t0; contacts that begin inside the step enter through the event correction. The path inside the
// step, for event location, is the cubic Hermite interpolant of (x0, v0) and (x1, v1).
#include "contact/events.hpp"
#include "contact/pass.hpp"
#include "integrate/integrators.hpp"
#include "integrate/path.hpp"

namespace fracdem::integrate {
namespace {

constexpr double kStageTime[4] = {0.0, 0.5, 0.5, 1.0};
constexpr double kStageWeight[4] = {1.0, 2.0, 2.0, 1.0};

// accelerations at a stage from the contacts touching at t0; records each contact's force there.
// Returns the power of the external forces.
template <class L, bool Rot>
double stage(const Model& m, State& st, detail::Cache& c, int s, double t0) {
  const Particles& P = st.particles;
  Contacts& ct = st.contacts;
  const double tau = t0 + kStageTime[s] * m.dt;
  contact::external_forces(m, st, tau, c.fe0);
  const double power = core::parallel_sum(P.size(), m.threads, [&](std::size_t i) { return dot(c.fe0[i], c.V[i]); });
  // each contact's force (its own record only), then the sums per particle in a fixed order
  const double h = kStageTime[s] * m.dt, w6 = kStageWeight[s] * m.dt / 6.0;
  core::parallel_for(ct.capacity(), m.threads, [&](std::size_t k) {
    c.F[k] = Vec3{};
    if constexpr (Rot) {
      c.tangent[k] = detail::Tangent{};
      if (s == 0) c.grown[k] = {}, c.friction_work[k] = 0.0, c.stage_rates[k] = {};
    }
    if (!ct.is_live(k) || !ct.touching(k)) return;
    const contact::Geometry g = contact::state_geometry(m, st, c, c.X, c.V, tau, k);
    const double F = g.overlap > 0.0 ? L::force(m, ct, k, g, kStageTime[s] * m.dt) : 0.0;
    c.F[k] = g.e * F;
    c.stage_force[k][s] = c.F[k];
    c.stage_work[k][s] = F * g.rate;
    c.stage_wall[k][s] = 0.0;
    if (ct.j[k] < 0) {
      const Wall& w = m.walls[wall_of(ct.j[k])];
      c.stage_wall[k][s] = F * dot(w.normal, w.velocity(tau));
    }
    if constexpr (Rot) {
      // the springs at the stage: the committed ones grown at the previous stage's rates (RK4's
      // own update of a state variable); their rates now go into the step's growth
      if (!(g.overlap > 0.0)) return;
      const auto& prev = c.stage_rates[k];
      const Vec3 grown[2] = {prev[0] * h, prev[1] * h};
      Vec3 rates[3];
      detail::Tangent& t = c.tangent[k];
      contact::tangent_state(m, ct, k, g, F, contact::state_partners(m, st, c.V, c.W, tau, k, g), h, t, nullptr, grown,
                             rates);
      c.stage_rates[k] = {rates[0], rates[1]};
      c.grown[k][0] += rates[0] * w6, c.grown[k][1] += rates[1] * w6;
      c.friction_work[k] += w6 * rates[2].x;
    }
  });
  contact::gather(m, st, c, c.fe0, c.A, Rot ? &c.AW : nullptr);
  core::parallel_for(P.size(), m.threads, [&](std::size_t i) {
    c.A[i] *= P.inv_mass[i];
    if constexpr (Rot) c.AW[i] *= P.inv_inertia[i];
  });
  return power;
}

// what RK4 gave contact k's partners: dt^2/6 (F1 + F2 + F3) in position, dt/6 (F1 + 2F2 + 2F3 + F4)
// in velocity (zero for a contact not touching at t0)
void own(const detail::Cache& c, const detail::Event& e, double dt, Vec3& moment, Vec3& impulse) {
  moment = impulse = Vec3{};
  if (!e.active0) return;
  const auto& F = c.stage_force[e.k];
  moment = (F[0] + F[1] + F[2]) * (dt * dt / 6.0);
  impulse = (F[0] + F[1] * 2.0 + F[2] * 2.0 + F[3]) * (dt / 6.0);
}

template <class L, bool Rot>
void step(const Model& m, State& st, detail::Cache& c) {
  Particles& P = st.particles;
  const std::size_t n = P.size();
  const double dt = m.dt, t0 = st.time, t1 = t0 + dt;
  const double t_next = m.start_time + static_cast<double>(st.step + 1) * dt;
  contact::prepare(m, st, c);
  const std::size_t cap = st.contacts.capacity();
  c.F.resize(std::max(c.F.size(), cap));
  c.stage_force.resize(std::max(c.stage_force.size(), cap));
  c.stage_work.resize(std::max(c.stage_work.size(), cap));
  c.stage_wall.resize(std::max(c.stage_wall.size(), cap));
  if constexpr (Rot) {
    c.tangent.resize(std::max(c.tangent.size(), cap));
    c.stage_rates.resize(std::max(c.stage_rates.size(), cap));
    c.grown.resize(std::max(c.grown.size(), cap));
    c.friction_work.resize(std::max(c.friction_work.size(), cap));
    c.W = P.w;
    c.AW.resize(n);
    c.sumAW.assign(n, Vec3{});
  }
  c.X = P.x, c.V = P.v;
  c.A.resize(n);
  c.sumV.assign(n, Vec3{}), c.sumA.assign(n, Vec3{});
  double ext = 0.0;
  for (int s = 0; s < 4; ++s) {
    if (s > 0) {
      const double h = kStageTime[s] * dt;
      core::parallel_for(n, m.threads, [&](std::size_t i) {
        c.X[i] = P.x[i] + c.V[i] * h;  // V, A still hold the previous stage's derivatives
        c.V[i] = P.v[i] + c.A[i] * h;
        if constexpr (Rot) c.W[i] = P.w[i] + c.AW[i] * h;
      });
    }
    ext += kStageWeight[s] * stage<L, Rot>(m, st, c, s, t0);
    core::parallel_for(n, m.threads, [&](std::size_t i) {
      c.sumV[i] += c.V[i] * kStageWeight[s];
      c.sumA[i] += c.A[i] * kStageWeight[s];
      if constexpr (Rot) c.sumAW[i] += c.AW[i] * kStageWeight[s];
    });
  }
  c.x1.resize(n), c.v1.resize(n);
  core::parallel_for(n, m.threads, [&](std::size_t i) {
    c.x1[i] = P.x[i] + c.sumV[i] * (dt / 6.0);
    c.v1[i] = P.v[i] + c.sumA[i] * (dt / 6.0);
  });
  if constexpr (Rot) {
    c.w1.resize(n), c.t1.resize(n);
    core::parallel_for(n, m.threads, [&](std::size_t i) { c.w1[i] = P.w[i] + c.sumAW[i] * (dt / 6.0); });
  }
  if (!contact::all_finite(m, c.x1, c.v1)) contact::fail_nonfinite(m, st, c, contact::first_nonfinite(c.x1, c.v1), t1);
  c.path_x1 = c.x1, c.path_v1 = c.v1;  // the path is RK4's own, before any correction
  // each particle's displacement over the step / dt, and the largest (pairs that touched only inside it)
  c.vp.resize(n);
  double reach = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    c.vp[i] = (c.x1[i] - P.x[i]) * (1.0 / dt);
    reach = std::max(reach, dot(c.vp[i], c.vp[i]));
  }
  reach = std::sqrt(reach) * dt;
  if (m.skin > 0.0 && !(reach <= 0.5 * m.skin)) contact::fail_travel(m, st, c, c.x1, c.v1, t1);

  // the list, the fused pass at the step's end (its forces are the State's f), new contacts
  const double limit = 0.25 * c.list.skin * c.list.skin;
  bool moved = m.neighbor == NeighborKind::LinkedCells;
  for (std::size_t i = 0; i < n && !moved; ++i) {
    const Vec3 d = c.box.separation(c.list.x_ref[i], c.x1[i]);
    moved = dot(d, d) > limit;
  }
  if (moved) contact::rebuild(m, st, c, c.x1);
  contact::classify<L, Rot>(m, st, c, c.x1, c.v1, t0, false, nullptr, reach, &c.vp);
  contact::merge_blocks(m, st, c, t0);
  const std::size_t nb = contact::block_count(n);
  for (std::size_t b = 0; b < nb; ++b)
    if (c.blocks[b].unstable >= 0)
      contact::fail_overlap(m, st, c, c.blocks[b].unstable, c.blocks[b].unstable_overlap, t1);

  // events on the Hermite path; their quadrature replaces RK4's own samples of their force
  const HermitePath path{dt, P.x, P.v, c.path_x1, c.path_v1};
  contact::resolve_events<L>(m, st, c, c.events, path, t0);
  for (const auto& e : c.events) {
    Vec3 om, oi;
    own(c, e, dt, om, oi);
    if (e.kind != detail::Event::Tension) contact::push(st, c.x1, e.k, e.moment - om);  // a release: velocities only
    contact::push(st, c.v1, e.k, e.impulse - oi);
  }
  contact::refresh<L, Rot>(m, st, c, c.x1, c.v1, t0, false);
  double over = 0.0;
  if (const auto k = contact::refreshed_unstable(m, st, c, over); k >= 0) contact::fail_overlap(m, st, c, k, over, t1);
  contact::external_forces(m, st, t_next, c.fe1);
  contact::gather(m, st, c, c.fe1, c.f1, Rot ? &c.t1 : nullptr);

  // the work of the contacts without events from the stages, in row order (each contact once)
  double work = 0.0, wall_work = 0.0;
  const auto stages_of = [&](std::int32_t k, double& w, double& ww) {
    if constexpr (Rot)  // friction's, of every contact its stages saw (events included)
      if (k >= 0 && static_cast<std::size_t>(k) < c.friction_work.size()) w += c.friction_work[k];
    if (k < 0 || c.in_event[k] || !st.contacts.touching(k)) return;
    for (int s = 0; s < 4; ++s) {
      w += kStageWeight[s] * c.stage_work[k][s] * dt / 6.0;
      ww += kStageWeight[s] * c.stage_wall[k][s] * dt / 6.0;
    }
  };
  const std::size_t nw = m.walls.size();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::int32_t s = c.list.row_upper(i); s < c.list.row_end(i); ++s)
      stages_of(c.list.contact[s], work, wall_work);
    for (std::size_t w = 0; w < nw; ++w) stages_of(c.wall_contact[i * nw + w], work, wall_work);
  }
  for (const auto& e : c.events) work += e.work, wall_work += e.wall_work;
  if (!contact::all_finite(m, c.x1, c.v1)) contact::fail_nonfinite(m, st, c, contact::first_nonfinite(c.x1, c.v1), t1);

  st.contact_work += work;
  st.external_work += ext * dt / 6.0 + wall_work;
  core::parallel_for(n, m.threads, [&](std::size_t i) { c.x1[i] = c.box.wrap(c.x1[i]); });
  contact::commit(m, st, c);
}

}  // namespace

void rk4_step(const Model& m, State& st, detail::Cache& c) {
  contact::with_law(m, [&]<class L>() {
    if (m.rotation)
      step<L, true>(m, st, c);
    else
      step<L, false>(m, st, c);
  });
}

}  // namespace fracdem::integrate
