// Classical Runge-Kutta (the paper's choice) for x'' = F(x, x', t) / m. Each stage evaluates the
// fractional term from the committed history plus the stage's provisional newest interval
// (docs/model.md, "Integrators, and the default"); histories are committed once, at the step's end. Stages see the
// contacts touching at t0; contacts that begin inside the step enter through the event correction. The path inside the
// step, for event location, is the cubic Hermite interpolant of (x0, v0) and (x1, v1).
#include "integrate/rk4.hpp"

#include "contact/pass.hpp"
#include "external/forces.hpp"
#include "integrate/path.hpp"

namespace fracdem::integrate {
namespace {

constexpr double kStageTime[4] = {0.0, 0.5, 0.5, 1.0};
constexpr double kStageWeight[4] = {1.0, 2.0, 2.0, 1.0};

// accelerations at a stage from the contacts touching at t0; records each contact's force there,
// and adds the stage's weight times each particle's external power to r.power.
template <class L, bool Rot>
void stage(const Model& m, State& st, contact::Workspace& c, Rk4Scratch& r, int s, double t0) {
  const Particles& ps = st.particles;
  Contacts& ct = st.contacts;
  contact::Scratch& sc = c.pass;
  const double tau = t0 + kStageTime[s] * m.dt;
  external::forces(m, st, tau, r.stage_external);
  core::parallel_for(ps.size(), m.threads, [&](std::size_t i) {
    const double p = kStageWeight[s] * dot(r.stage_external[i], r.V[i]);
    r.power[i] = s == 0 ? p : r.power[i] + p;
  });
  // each contact's force (its own record only), then the sums per particle in a fixed order
  const double h = kStageTime[s] * m.dt, w6 = kStageWeight[s] * m.dt / 6.0;
  core::parallel_for(ct.capacity(), m.threads, [&](std::size_t k) {
    sc.F[k] = Vec3{};
    if constexpr (Rot) {
      sc.tangent[k] = detail::Tangent{};
      if (s == 0) r.grown[k] = {}, r.friction_work[k] = 0.0, r.stage_rates[k] = {};
    }
    if (m.vector_offset >= 0 && s == 0) r.off_work[k] = 0.0;
    if (!ct.is_live(k) || !ct.touching(k)) return;
    const contact::Geometry g = contact::state_geometry(m, st, c, r.X, r.V, tau, k);
    const contact::Force f =
        g.overlap > 0.0 ? L::force(m, ct, k, g, kStageTime[s] * m.dt) : contact::Force{0.0, g.e * 0.0};
    const double F = f.P;
    sc.F[k] = f.F;
    r.stage_force[k][s] = g.e * F;  // (the normal part: what an event's quadrature replaces)
    r.stage_work[k][s] = F * g.rate;
    // the vector overlap's part off the normal: its power, of every contact the stages see
    const bool vector = m.vector_offset >= 0 && g.overlap > 0.0;
    if (vector) [[unlikely]] {
      const contact::Partners pp = contact::state_partners(m, st, c, r.X, r.V, Rot ? &r.W : nullptr, tau, k, g);
      r.off_work[k] += w6 * contact::off_normal_power(f.F, F, g, pp);
    }
    r.stage_wall[k][s] = 0.0;
    const bool moving = ct.j[k] < 0 && m.walls[wall_of(ct.j[k])].moves();
    // a moving wall's power on the particle: its normal force's, and friction's below
    const contact::WallContact wc =
        moving ? contact::state_wall_contact(m, st, r.X, r.V, tau, k) : contact::WallContact{};
    if (moving) r.stage_wall[k][s] = -contact::wall_power(wc, f.F);
    if constexpr (Rot) {
      // the springs at the stage: the committed ones grown at the previous stage's rates (RK4's
      // own update of a state variable); their rates now go into the step's growth
      if (!(g.overlap > 0.0)) return;
      const auto& prev = r.stage_rates[k];
      const Vec3 grown[2] = {prev[0] * h, prev[1] * h};
      Vec3 rates[3];
      detail::Tangent& t = sc.tangent[k];
      const contact::Partners pp = contact::state_partners(m, st, c, r.X, r.V, &r.W, tau, k, g);
      contact::tangent_state(m, ct, k, g, F, pp, h, t, nullptr, grown, rates);
      if (vector) [[unlikely]]
        contact::off_normal_torques(f.F, F, g, pp, t);
      // (the rolling torque on the particle M = -t.Tj for a wall: its power at the wall's spin)
      if (moving) r.stage_wall[k][s] -= contact::wall_power(wc, t.F) + dot(t.Tj, wc.omega);
      r.stage_rates[k] = {rates[0], rates[1]};
      r.grown[k][0] += rates[0] * w6, r.grown[k][1] += rates[1] * w6;
      r.friction_work[k] += w6 * rates[2].x;
    }
  });
  contact::gather(m, st, c, r.stage_external, r.A, Rot ? &r.AW : nullptr);
  core::parallel_for(ps.size(), m.threads, [&](std::size_t i) {
    r.A[i] *= ps.inv_mass[i];
    if constexpr (Rot) r.AW[i] *= ps.inv_inertia[i];
  });
  if (c.split.stage) c.split.stage(r.A, Rot ? &r.AW : nullptr);
}

// what RK4 gave contact k's partners: dt^2/6 (F1 + F2 + F3) in position, dt/6 (F1 + 2F2 + 2F3 + F4)
// in velocity (zero for a contact not touching at t0)
void own(const Rk4Scratch& r, const detail::Event& e, double dt, Vec3& moment, Vec3& impulse) {
  moment = impulse = Vec3{};
  if (!e.active0) return;
  const auto& F = r.stage_force[e.k];
  moment = (F[0] + F[1] + F[2]) * (dt * dt / 6.0);
  impulse = (F[0] + F[1] * 2.0 + F[2] * 2.0 + F[3]) * (dt / 6.0);
}

// the four stages, and the step's end from them (end.x1, v1, w1). Returns the external forces'
// power summed with the stages' weights (r.power).
template <class L, bool Rot>
void stages(const Model& m, State& st, contact::Workspace& c, Rk4Scratch& r) {
  const Particles& ps = st.particles;
  const std::size_t n = ps.size();
  const double dt = m.dt, t0 = st.time;
  const std::size_t cap = st.contacts.capacity();
  c.pass.F.resize(std::max(c.pass.F.size(), cap));
  r.stage_force.resize(std::max(r.stage_force.size(), cap));
  r.stage_work.resize(std::max(r.stage_work.size(), cap));
  r.stage_wall.resize(std::max(r.stage_wall.size(), cap));
  if (m.vector_offset >= 0) r.off_work.resize(std::max(r.off_work.size(), cap));
  if constexpr (Rot) {
    c.pass.tangent.resize(std::max(c.pass.tangent.size(), cap));
    r.stage_rates.resize(std::max(r.stage_rates.size(), cap));
    r.grown.resize(std::max(r.grown.size(), cap));
    r.friction_work.resize(std::max(r.friction_work.size(), cap));
    r.W = ps.w;
    r.AW.resize(n);
    r.sumAW.assign(n, Vec3{});
  }
  r.X = ps.x, r.V = ps.v;
  r.A.resize(n);
  r.sumV.assign(n, Vec3{}), r.sumA.assign(n, Vec3{});
  r.power.resize(n);
  for (int s = 0; s < 4; ++s) {
    if (s > 0) {
      const double h = kStageTime[s] * dt;
      core::parallel_for(n, m.threads, [&](std::size_t i) {
        r.X[i] = ps.x[i] + r.V[i] * h;  // V, A still hold the previous stage's derivatives
        r.V[i] = ps.v[i] + r.A[i] * h;
        if constexpr (Rot) r.W[i] = ps.w[i] + r.AW[i] * h;
      });
    }
    stage<L, Rot>(m, st, c, r, s, t0);
    core::parallel_for(n, m.threads, [&](std::size_t i) {
      r.sumV[i] += r.V[i] * kStageWeight[s];
      r.sumA[i] += r.A[i] * kStageWeight[s];
      if constexpr (Rot) r.sumAW[i] += r.AW[i] * kStageWeight[s];
    });
  }
  contact::StepEnd& end = c.end;
  end.x1.resize(n), end.v1.resize(n);
  core::parallel_for(n, m.threads, [&](std::size_t i) {
    end.x1[i] = ps.x[i] + r.sumV[i] * (dt / 6.0);
    end.v1[i] = ps.v[i] + r.sumA[i] * (dt / 6.0);
  });
  if constexpr (Rot) {
    end.w1.resize(n), end.t1.resize(n);
    core::parallel_for(n, m.threads, [&](std::size_t i) { end.w1[i] = ps.w[i] + r.sumAW[i] * (dt / 6.0); });
  }
}

// each particle's displacement over the step / dt (r.chord), and the largest displacement (pairs
// that touched only inside it)
double chords(const State& st, const contact::Workspace& c, Rk4Scratch& r, double dt) {
  const Particles& ps = st.particles;
  const std::size_t n = ps.size();
  r.chord.resize(n);
  Vec3* chord = r.chord.data();
  const Vec3 *x0 = ps.x.data(), *x1 = c.end.x1.data();
  double reach = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 u = (x1[i] - x0[i]) * (1.0 / dt);
    chord[i] = u;
    reach = std::max(reach, dot(u, u));
  }
  return std::sqrt(reach) * dt;
}

// the events on the Hermite path; their quadrature replaces RK4's own samples of their force.
// Then the end state of the event contacts, and the forces at the step's end.
template <class L, bool Rot>
void correct_events(const Model& m, State& st, contact::Workspace& c, Rk4Scratch& r) {
  const Particles& ps = st.particles;
  const double dt = m.dt, t0 = st.time, t1 = t0 + dt;
  const double t_next = m.start_time + static_cast<double>(st.step + 1) * dt;
  contact::StepEnd& end = c.end;
  const HermitePath path{dt, ps.x, ps.v, r.path_x1, r.path_v1};
  contact::resolve_events<L>(m, st, c, c.pass.events, path, t0);
  for (const auto& e : c.pass.events) {
    Vec3 om, oi;
    own(r, e, dt, om, oi);
    if (e.kind != detail::Event::Tension) contact::push(st, end.x1, e.k, e.moment - om);  // a release: velocities only
    contact::push(st, end.v1, e.k, e.impulse - oi);
  }
  if (c.split.corrected) c.split.corrected(end.x1);
  contact::refresh<L, Rot>(m, st, c, end.x1, end.v1, t0, false);
  double over = 0.0;
  if (const auto k = contact::refreshed_unstable(m, st, c, over); k >= 0) contact::fail_overlap(m, st, c, k, over, t1);
  external::forces(m, st, t_next, r.end_external);
  contact::gather(m, st, c, r.end_external, end.f1, Rot ? &end.t1 : nullptr);
}

// each row's work over the step: its contacts' without events from the stages (in row order), the
// external forces' from their power at the stages and the moving walls'; then the events', each
// to its contact's lower id's row
template <bool Rot>
void stage_work(const Model& m, State& st, contact::Workspace& c, const Rk4Scratch& r) {
  const double dt = m.dt;
  contact::Scratch& sc = c.pass;
  const auto stages_of = [&](std::int32_t k, double& w, double& ww) {
    if constexpr (Rot)  // friction's, of every contact its stages saw (events included)
      if (k >= 0 && static_cast<std::size_t>(k) < r.friction_work.size()) w += r.friction_work[k];
    if (k >= 0 && static_cast<std::size_t>(k) < r.off_work.size()) w += r.off_work[k];  // (likewise)
    if (k < 0 || sc.in_event[k] || !st.contacts.touching(k)) return;
    for (int s = 0; s < 4; ++s) {
      w += kStageWeight[s] * r.stage_work[k][s] * dt / 6.0;
      ww += kStageWeight[s] * r.stage_wall[k][s] * dt / 6.0;
    }
  };
  const std::size_t n = st.particles.size(), nw = m.walls.size();
  core::parallel_for(n, m.threads, [&](std::size_t i) {
    double w = 0.0, ww = 0.0;
    for (std::int32_t s = c.list.row_upper(i); s < c.list.row_end(i); ++s) stages_of(c.list.contact(s), w, ww);
    for (std::size_t q = 0; q < nw; ++q) stages_of(c.wall_contact[i * nw + q], w, ww);
    sc.row_work[i] = w;
    sc.row_external[i] = ww + r.power[i] * dt / 6.0;
  });
  for (const auto& e : sc.events) {  // (in the order of their pairs' ids)
    const std::int32_t i = st.contacts.i[e.k];
    sc.row_work[i] += e.work, sc.row_external[i] += e.wall_work;
  }
}

// a split run: whether some owned particle would end the next step more than c.split.reach from
// where it was at the split (its drift at the step's end, as Verlet's; a wrap counts)
bool split_moved(const State& st, const contact::Workspace& c, double dt) {
  const Particles& ps = st.particles;
  const contact::StepEnd& end = c.end;
  const std::vector<Vec3>& from = *c.split.from;
  const double reach2 = c.split.reach * c.split.reach;
  for (std::size_t i = 0; i < st.owned(); ++i) {
    const Vec3 d = end.x1[i] + (end.v1[i] + end.f1[i] * (0.5 * dt * ps.inv_mass[i])) * dt - from[i];
    if (!(dot(d, d) <= reach2)) return true;
  }
  return false;
}

template <class L, bool Rot>
void step(const Model& m, State& st, contact::Workspace& c, Rk4Scratch& r) {
  const Particles& ps = st.particles;
  const std::size_t n = ps.size();
  const double dt = m.dt, t0 = st.time, t1 = t0 + dt;
  contact::prepare(m, st, c);
  if (c.renumber_due || contact::scattered(st)) contact::renumber(m, st, c);
  contact::box_for_step(c, t0, t1);
  contact::StepEnd& end = c.end;
  stages<L, Rot>(m, st, c, r);
  if (!contact::all_finite(m, end.x1, end.v1))
    contact::fail_nonfinite(m, st, c, contact::first_nonfinite(end.x1, end.v1), t1);
  r.path_x1 = end.x1, r.path_v1 = end.v1;  // the path is RK4's own, before any correction
  const double reach = chords(st, c, r, dt);
  if (m.skin > 0.0 && !(reach <= 0.5 * m.skin)) contact::fail_travel(m, st, c, end.x1, end.v1, t1);

  // the list, the fused pass at the step's end (its forces are the State's f), new contacts
  const double limit = c.list.stale2(c.box);
  bool moved = m.neighbor == NeighborKind::LinkedCells;
  for (std::size_t i = 0; i < n && !moved; ++i) {
    const Vec3 d = c.box.separation(c.list.x_ref[i], end.x1[i]);
    moved = dot(d, d) > limit;
  }
  // (the stages' scratch is by contact slot: the renumbering waits for the next step)
  if (moved) contact::rebuild(m, st, c, end.x1, false);
  contact::classify<L, Rot>(m, st, c,
                            {.x1 = end.x1,
                             .vr = end.v1,
                             .t0 = t0,
                             .trapezoid = false,
                             .reach = reach,
                             .chord = &r.chord,
                             .grown = r.grown.data()});
  contact::merge_blocks(m, st, c, t0);
  const std::size_t nb = contact::block_count(n);
  for (std::size_t b = 0; b < nb; ++b)
    if (const detail::Block& blk = c.pass.blocks[b]; blk.unstable >= 0)
      contact::fail_overlap(m, st, c, blk.unstable, blk.unstable_overlap, t1);

  correct_events<L, Rot>(m, st, c, r);
  stage_work<Rot>(m, st, c, r);
  if (!contact::all_finite(m, end.x1, end.v1))
    contact::fail_nonfinite(m, st, c, contact::first_nonfinite(end.x1, end.v1), t1);

  if (c.box.sheared()) {  // (the boosts' energy is the shear's work)
    for (std::size_t i = 0; i < n; ++i)
      c.pass.row_external[i] += neighbor::wrap_particle(c.box, end.x1[i], end.v1[i], ps.mass[i]);
  } else {
    core::parallel_for(n, m.threads, [&](std::size_t i) { end.x1[i] = c.box.wrap(end.x1[i]); });
  }
  if (c.split.from) c.split.moved = split_moved(st, c, dt);
  if (c.split.before_commit) c.split.before_commit();
  contact::commit(m, st, c);
}

}  // namespace

void rk4_step(const Model& m, State& st, contact::Workspace& c, Rk4Scratch& s) {
  contact::with_law(m, [&]<class L>() {
    if (m.rotation)
      step<L, true>(m, st, c, s);
    else
      step<L, false>(m, st, c, s);
  });
}

}  // namespace fracdem::integrate
