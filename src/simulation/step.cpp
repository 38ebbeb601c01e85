// One step: the integrator, then the changes to the particle set (population.hpp).
#include "eventdriven/step.hpp"
#include "fracdem/simulation.hpp"
#include "integrate/rk4.hpp"
#include "integrate/verlet.hpp"
#include "simulation/cache.hpp"
#include "simulation/population.hpp"
#include "simulation/shear.hpp"
#include "simulation/step.hpp"
#include "simulation/walls.hpp"

namespace fracdem {

void detail::advance(const Model& model, State& state) {
  if (!state.cache) state.cache.renew();
  detail::Cache& c = *state.cache;
  walls::servo_velocities(model, state);
  switch (model.integrator) {
    case IntegratorKind::Verlet:
      integrate::verlet_step(model, state, c.contact, c.verlet);
      break;
    case IntegratorKind::RK4:
      integrate::rk4_step(model, state, c.contact, c.rk4);
      break;
    case IntegratorKind::EventDriven:
      eventdriven::step(model, state, c.eventdriven);
      break;
  }
  walls::servo_advance(model, state, model.dt);
}

void step(const Model& model, State& state) {
  if (!state.cache) state.cache.renew();
  detail::Cache& c = *state.cache;
  if (!c.contact.ready) c.shear.ready = false;  // (the State was changed between steps)
  const double start = model.domain.shear.on() ? shear::power(model, state, c.shear) : 0.0;
  detail::advance(model, state);
  population::after_step(model, state, c);
  if (model.domain.shear.on()) shear::account(model, state, c.shear, start);
}

}  // namespace fracdem
