#pragma once
// One file per scheme (docs/architecture.md): each advances the State by one step through the contact
// passes of contact/pass.hpp. A failed step throws UnstableError with the State as it was.
#include "contact/cache.hpp"
#include "fracdem/model.hpp"
#include "fracdem/state.hpp"

namespace fracdem::integrate {
void verlet_step(const Model& m, State& st, detail::Cache& c);
void rk4_step(const Model& m, State& st, detail::Cache& c);
}  // namespace fracdem::integrate
