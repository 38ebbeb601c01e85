// The State's members and the initial State of a compiled Spec.
#include <algorithm>

#include "contact/cache.hpp"
#include "contact/pass.hpp"
#include "fracdem/simulation.hpp"
#include "fractional/caputo.hpp"
#include "model/build.hpp"

namespace fracdem {

State::State() : cache(std::make_unique<detail::Cache>()) {}
State::~State() = default;
State::State(State&&) noexcept = default;
State& State::operator=(State&&) noexcept = default;
// a copy is the state alone: the cache is rebuilt (it never changes results)
State::State(const State& o)
    : step(o.step),
      time(o.time),
      particles(o.particles),
      next_id(o.next_id),
      contacts(o.contacts),
      events(o.events),
      contact_work(o.contact_work),
      external_work(o.external_work),
      initial_kinetic(o.initial_kinetic),
      removed_kinetic(o.removed_kinetic),
      inserted_kinetic(o.inserted_kinetic),
      contacts_begun(o.contacts_begun),
      contacts_ended(o.contacts_ended),
      inserted(o.inserted),
      particles_removed(o.particles_removed),
      index_of_id(o.index_of_id),
      cache(std::make_unique<detail::Cache>()) {}
State& State::operator=(const State& o) {
  if (this != &o) *this = State(o);
  return *this;
}

void State::reindex() {
  index_of_id.assign(static_cast<std::size_t>(std::max<std::int64_t>(next_id, 0)), -1);
  for (std::size_t i = 0; i < particles.size(); ++i)
    index_of_id[static_cast<std::size_t>(particles.id[i])] = static_cast<std::int32_t>(i);
}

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
  s.contacts.state_size = m.contact_state_size;
  for (const auto& in : m.interactions)
    if (in.caputo) {
      s.contacts.young_stride = std::max(s.contacts.young_stride, in.caputo->young_stride());
      s.contacts.old_stride = std::max(s.contacts.old_stride, in.caputo->old_stride());
    }
  s.inserted.assign(m.inserters.size(), 0);
  s.reindex();
  contact::external_forces(m, s, s.time, s.particles.f);
  const Particles& P = s.particles;
  for (std::size_t i = 0; i < P.size(); ++i) s.initial_kinetic += P.kinetic(i);
  return out;
}

}  // namespace fracdem
