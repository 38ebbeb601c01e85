#pragma once
// One file per scheme (ARCHITECTURE.md): each advances the State by one step through the shared
// contact machinery of simulation/step_context.hpp.
#include "fracdem/model.hpp"
#include "fracdem/state.hpp"

namespace fracdem::detail {
struct Cache;
void verlet_step(const Model& m, State& st, Cache& cache);
void rk4_step(const Model& m, State& st, Cache& cache);
}  // namespace fracdem::detail
