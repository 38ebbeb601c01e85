#pragma once
// A step's parts (fracdem::step is advance, then population::after_step): a run split between
// processes meets between them.
#include "fracdem/model.hpp"
#include "fracdem/state.hpp"

namespace fracdem::detail {

/// The integrator's step, with the servo walls' motion (and nothing that changes the particle set).
void advance(const Model& model, State& state);

}  // namespace fracdem::detail
