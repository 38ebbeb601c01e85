// Classical Runge-Kutta (the paper's choice) for x'' = F(x, x', t) / m. Each stage evaluates the
// fractional term from the committed history plus the stage's provisional newest interval
// (MODEL.md section 5); histories are committed once, at the step's end. The path inside the
// step, for event location, is the cubic Hermite interpolant of (x0, v0) and (x1, v1).
#include "core/parallel.hpp"
#include "integrate/integrators.hpp"
#include "simulation/step_context.hpp"

namespace fracdem::detail {
namespace {

constexpr double kStageTime[4] = {0.0, 0.5, 0.5, 1.0};
constexpr double kStageWeight[4] = {1.0, 2.0, 2.0, 1.0};

// accelerations at a stage from the contacts touching at t0; records each contact's force
double stage_accelerations(const Model& m, State& st, Cache& cache, int stage, const std::vector<Vec3>& X,
                           const std::vector<Vec3>& V, std::vector<Vec3>& A) {
  const double tau = st.time + kStageTime[stage] * m.dt;
  external_forces(m, tau, X, V, A);
  double ext_power = 0.0;
  ext_power = core::parallel_sum(m.size(), m.threads, [&](std::size_t i) { return dot(A[i], V[i]); });
  // each contact's force in parallel, then the sums into A in table order
  const std::size_t nc = st.contacts.size();
  core::parallel_for(nc, m.threads, [&](std::size_t k) {
    const Contact& c = st.contacts.contacts[k];
    StepInfo& in = cache.info[k];
    if (!in.active0) return;
    const Geometry g = state_geometry(m, X, V, tau, c);
    const double P = g.overlap > 0.0 ? law_force(m, st.contacts, c, g, kStageTime[stage] * m.dt) : 0.0;
    StageRecord& sr = cache.stages[k];
    sr.force[stage] = g.e * P;
    sr.work[stage] = P * g.rate;
    if (c.j < 0) {
      const Wall& w = m.walls[wall_of(c.j)];
      sr.wall[stage] = P * dot(w.normal, w.velocity(tau));
    }
  });
  for (std::size_t k = 0; k < nc; ++k) {
    const Contact& c = st.contacts.contacts[k];
    const StepInfo& in = cache.info[k];
    if (!in.active0) continue;
    A[c.i] -= cache.stages[k].force[stage];
    if (c.j >= 0) A[c.j] += cache.stages[k].force[stage];
  }
  core::parallel_for(m.size(), m.threads, [&](std::size_t i) { A[i] *= m.inv_mass[i]; });
  return ext_power;
}

}  // namespace

void rk4_step(const Model& m, State& st, Cache& cache) {
  const std::size_t n = m.size();
  const double dt = m.dt;
  cache.x0 = st.x;
  cache.v0 = st.v;
  begin_step(m, st, cache);
  cache.stages.assign(st.contacts.size(), StageRecord{});
  std::vector<Vec3> X = st.x, V = st.v, A(n), sumV(n), sumA(n);
  double ext = 0.0;
  for (int s = 0; s < 4; ++s) {
    if (s > 0) {
      const double h = kStageTime[s] * dt;
      core::parallel_for(n, m.threads, [&](std::size_t i) {
        X[i] = cache.x0[i] + V[i] * h;  // V, A still hold the previous stage's derivatives
        V[i] = cache.v0[i] + A[i] * h;
      });
    }
    ext += kStageWeight[s] * stage_accelerations(m, st, cache, s, X, V, A);
    core::parallel_for(n, m.threads, [&](std::size_t i) {
      sumV[i] += V[i] * kStageWeight[s];
      sumA[i] += A[i] * kStageWeight[s];
    });
  }
  cache.x1.resize(n), cache.v1.resize(n);
  core::parallel_for(n, m.threads, [&](std::size_t i) {
    cache.x1[i] = cache.x0[i] + sumV[i] * (dt / 6.0);
    cache.v1[i] = cache.v0[i] + sumA[i] * (dt / 6.0);
  });
  st.external_work += ext * dt / 6.0;

  const Path path{Path::Kind::Hermite, dt, &cache.x0, &cache.v0, nullptr, &cache.x1, &cache.v1};
  detect_events(m, st, cache, path);
  event_quadrature(m, st, cache, path);
  // RK4 gave a contact dt^2/6 (F1 + F2 + F3) in position and dt/6 (F1 + 2F2 + 2F3 + F4) in velocity
  const auto& contacts = st.contacts.contacts;
  cache.stages.resize(contacts.size());  // contacts begun in this step: no samples
  const auto own = [&](std::size_t k, Vec3& moment, Vec3& impulse) {
    const Vec3* F = cache.stages[k].force;
    moment = (F[0] + F[1] + F[2]) * (dt * dt / 6.0);
    impulse = (F[0] + F[1] * 2.0 + F[2] * 2.0 + F[3]) * (dt / 6.0);
  };
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    const StepInfo& in = cache.info[k];
    if (!in.event) continue;
    Vec3 om, oi;
    own(k, om, oi);
    apply_correction(m, contacts[k], in.moment - om, in.impulse - oi, cache);
  }
  // what each contact has given the velocities so far, should the no-tension rule cut it below
  std::vector<Vec3> given(contacts.size());
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    Vec3 om;
    if (cache.info[k].event)
      given[k] = cache.info[k].impulse;
    else
      own(k, om, given[k]);
  }
  const auto released = end_forces(m, st, cache, path, cache.x1, cache.v1);
  if (!released.empty()) {
    // the rule cut these forces inside the step: velocities only, positions stand
    event_quadrature(m, st, cache, path);
    for (auto k : released) apply_correction(m, contacts[k], Vec3{}, cache.info[k].impulse - given[k], cache);
  }
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    StepInfo& in = cache.info[k];
    if (in.event) continue;
    in.work = in.wall_work = 0.0;
    for (int s = 0; s < 4; ++s) {
      in.work += kStageWeight[s] * cache.stages[k].work[s] * dt / 6.0;
      in.wall_work += kStageWeight[s] * cache.stages[k].wall[s] * dt / 6.0;
    }
  }
  finish(m, st, cache);
}

}  // namespace fracdem::detail
