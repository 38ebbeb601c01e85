#include "fracdem/simulation.hpp"
#include "integrate/integrators.hpp"
#include "simulation/step_context.hpp"

namespace fracdem {

State::State() : cache(std::make_unique<detail::Cache>()) {}
State::~State() = default;
State::State(State&&) noexcept = default;
State& State::operator=(State&&) noexcept = default;
// a copy is the state alone: the cache is rebuilt (it never changes results)
State::State(const State& o)
    : step(o.step),
      time(o.time),
      x(o.x),
      v(o.v),
      f(o.f),
      contacts(o.contacts),
      events(o.events),
      contact_work(o.contact_work),
      external_work(o.external_work),
      initial_kinetic(o.initial_kinetic),
      contacts_begun(o.contacts_begun),
      contacts_ended(o.contacts_ended),
      cache(std::make_unique<detail::Cache>()) {}
State& State::operator=(const State& o) {
  if (this != &o) *this = State(o);
  return *this;
}

void step(const Model& model, State& state) {
  if (!state.cache) state.cache = std::make_unique<detail::Cache>();
  switch (model.integrator) {
    case IntegratorKind::Verlet:
      detail::verlet_step(model, state, *state.cache);
      break;
    case IntegratorKind::RK4:
      detail::rk4_step(model, state, *state.cache);
      break;
  }
}

}  // namespace fracdem
