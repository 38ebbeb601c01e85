#pragma once
// The servo walls' motion over a step: a velocity along the normal from the force the particles
// exert at its start (v = gain (target - force), within max_speed), held through the step.
#include "fracdem/state.hpp"

namespace fracdem::walls {

/// Each servo wall's velocity for the step about to be taken (State::walls).
void servo_velocities(const Model& m, State& st);
/// Each servo wall moved by its velocity over dt, once the step is taken.
void servo_advance(const Model& m, State& st, double dt);

}  // namespace fracdem::walls
