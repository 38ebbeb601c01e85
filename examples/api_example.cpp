// fracdem as a library, through its public headers alone (include/fracdem/): a scenario built in
// code, compiled and stepped; particles read by their ids while the run goes on, one added and one
// taken out. Build it against the `fracdem` target (see examples/CMakeLists.txt).
#include <cmath>
#include <cstdio>

#include "fracdem/simulation.hpp"

int main() {
  using namespace fracdem;
  // three spheres dropped onto a floor in a 2-D box, fractional law a = 0.1 (k and c from a
  // contact time of 0.1 ms and a restitution of 0.9), default Verlet integrator
  Spec s;
  s.dimension = 2;
  s.step = 2e-6;
  s.gravity = {0.0, -9.81, 0.0};
  s.contact.kind = laws::Kind::Fractional;
  s.contact.alpha = 0.1;
  s.contact.contact_time = 1e-4;
  s.contact.restitution = 0.9;
  s.walls.push_back({"floor", {0.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, std::nullopt});
  for (int i = 0; i < 3; ++i)
    s.particles.push_back(
        {1.4e-3, 1.35e-5, "grain", {0.004 * i, 0.002 + 0.001 * i, 0.0}, {0.0, -0.2, 0.0}, {}, std::nullopt});
  Compiled c = compile(s);
  if (!c.ok()) {
    for (const auto& p : c.problems) std::fprintf(stderr, "%s: %s\n", p.where.c_str(), p.what.c_str());
    return 2;
  }
  State st = c.state;
  int begins = 0;
  const auto run = [&](int steps) {
    for (int n = 0; n < steps; ++n) {
      step(c.model, st);
      for (const auto& e : st.events) begins += e.type == ContactEvent::Type::Begin;
      st.events.clear();
    }
  };
  run(5000);  // 10 ms: they land and bounce
  std::printf("t = %.4f s: %d contacts begun; particle 2 at y = %.6f m\n", st.time, begins, st.position(2).y);
  // pour one more in from above, then take particle 0 out
  NewParticle p;
  p.position = {0.008, 0.01, 0.0};
  p.velocity = {0.0, -0.5, 0.0};
  p.radius = 1.4e-3;
  p.mass = 1.35e-5;
  const std::int64_t id = insert_particle(c.model, st, p);
  run(5000);
  remove_particle(c.model, st, 0);
  run(5000);
  const Diagnostics d = diagnostics(c.model, st);
  std::printf("t = %.4f s: %lld particles (new id %lld at y = %.6f m), %lld touching, energy balance %.1e J\n", st.time,
              static_cast<long long>(d.particles), static_cast<long long>(id), st.position(id).y,
              static_cast<long long>(d.contacts), d.energy_error);
  return st.index_of(0) == -1 && d.particles == 3 && std::isfinite(d.energy_error) ? 0 : 1;
}
