// compile(): a Spec checked and built (model/build.hpp), and the initial State: the particles, the
// contact table laid out for the model's laws, the forces at the start.
#include <algorithm>

#include "contact/table.hpp"
#include "external/forces.hpp"
#include "fracdem/simulation.hpp"
#include "model/build.hpp"

namespace fracdem {

Compiled compile(const Spec& spec) {
  model::Built b = model::build(spec);
  Compiled out;
  out.model = std::move(b.model);
  out.problems = std::move(b.problems);
  out.warnings = std::move(b.warnings);
  if (!out.ok()) return out;
  const Model& m = out.model;
  State& s = out.state;
  s.particles = std::move(b.particles);
  s.next_id = static_cast<std::int64_t>(s.particles.size());
  s.time = m.start_time;
  s.walls.assign(m.walls.size(), WallState{});
  contact::Table(s.contacts).lay_out(m);
  s.inserted.assign(m.inserters.size(), 0);
  s.reindex();
  external::forces(m, s, s.time, s.particles.f);
  const Particles& ps = s.particles;
  for (std::size_t i = 0; i < ps.size(); ++i) s.initial_kinetic += ps.kinetic(i);
  return out;
}

}  // namespace fracdem
