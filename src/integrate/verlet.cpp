// Velocity Verlet (kick-drift-kick) with one force evaluation per step, as in LAMMPS and
// LIGGGHTS: rate-dependent forces see the half-step velocity. Its path inside a step is
// x0 + s v0 + s^2/2 a0, on which events are located exactly.
#include "core/parallel.hpp"
#include "integrate/integrators.hpp"
#include "simulation/step_context.hpp"

namespace fracdem::detail {

void verlet_step(const Model& m, State& st, Cache& cache) {
  const std::size_t n = m.size();
  const double dt = m.dt, t0 = st.time;
  cache.x0 = st.x;
  cache.v0 = st.v;
  cache.a0.resize(n), cache.vh.resize(n), cache.x1.resize(n), cache.fe0.resize(n);
  core::parallel_for(n, m.threads, [&](std::size_t i) {
    cache.a0[i] = st.f[i] * m.inv_mass[i];
    cache.vh[i] = st.v[i] + cache.a0[i] * (0.5 * dt);
    cache.x1[i] = st.x[i] + cache.vh[i] * dt;
  });
  external_forces(m, t0, st.x, st.v, cache.fe0);
  cache.v1.resize(n);
  const Path path{Path::Kind::Quadratic, dt, &cache.x0, &cache.v0, &cache.a0, nullptr, nullptr};
  begin_step(m, st, cache);
  detect_events(m, st, cache, path);
  event_quadrature(m, st, cache, path);

  // positions: Verlet moved by dt^2/2 P0 e0 for a contact touching at t0
  const auto& contacts = st.contacts.contacts;
  const auto start_normal = [&](const Contact& c, const StepInfo& in) {
    return in.active0 ? state_geometry(m, cache.x0, cache.v0, t0, c).e : Vec3{};
  };
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    const StepInfo& in = cache.info[k];
    if (!in.event) continue;
    const Vec3 own = start_normal(contacts[k], in) * (0.5 * dt * dt * contacts[k].force);
    apply_correction(m, contacts[k], in.moment - own, Vec3{}, cache);
  }
  const auto released = end_forces(m, st, cache, path, cache.x1, cache.vh);
  if (!released.empty()) event_quadrature(m, st, cache, path);

  // the closing kick, then velocities: Verlet gave dt/2 (P0 e0 + P1 e1) to an event contact
  core::parallel_for(n, m.threads,
                     [&](std::size_t i) { cache.v1[i] = cache.vh[i] + cache.f1[i] * (0.5 * dt * m.inv_mass[i]); });
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    StepInfo& in = cache.info[k];
    const Contact& c = contacts[k];
    if (in.event) {
      const Vec3 own = (start_normal(c, in) * c.force + in.end.e * in.force1) * (0.5 * dt);
      apply_correction(m, c, Vec3{}, in.impulse - own, cache);
    } else {
      // trapezoidal work over the whole step
      in.work = 0.5 * (c.force + in.force1) * (in.end.overlap - c.overlap);
      if (c.j < 0) {
        const Wall& w = m.walls[wall_of(c.j)];
        in.wall_work =
            0.5 * dt * (c.force * dot(w.normal, w.velocity(t0)) + in.force1 * dot(w.normal, w.velocity(t0 + dt)));
      }
    }
  }
  const double ext = core::parallel_sum(
      n, m.threads, [&](std::size_t i) { return dot(cache.fe0[i], cache.v0[i]) + dot(cache.fe1[i], cache.v1[i]); });
  st.external_work += 0.5 * dt * ext;
  finish(m, st, cache);
}

}  // namespace fracdem::detail
