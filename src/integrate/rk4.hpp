#pragma once
// Classical Runge-Kutta: its step, and the scratch only it uses. A failed step throws
// UnstableError with the State as it was.
#include <array>
#include <vector>

#include "contact/workspace.hpp"
#include "fracdem/model.hpp"
#include "fracdem/state.hpp"

namespace fracdem::integrate {

struct Rk4Scratch {
  // per contact slot: its force, power and moving wall's power at the four stages
  std::vector<std::array<Vec3, 4>> stage_force;
  std::vector<std::array<double, 4>> stage_work, stage_wall;
  // per contact slot, with friction: the slip and rolling rates at the last stage, what they add
  // up to over the step (the springs' growth), and friction's work
  std::vector<std::array<Vec3, 2>> stage_rates, grown;
  std::vector<double> friction_work;
  // per contact slot, under the vector overlap: the work of its part off the normal over the stages
  std::vector<double> off_work;
  // per particle: a stage's position, velocity, acceleration, angular velocity and acceleration,
  // and the weighted sums of the derivatives over the stages
  std::vector<Vec3> X, V, A, W, AW;
  std::vector<Vec3> sumV, sumA, sumAW;
  std::vector<Vec3> path_x1, path_v1;              // RK4's own end of the step, before any event correction
  std::vector<Vec3> chord;                         // each particle's displacement over the step / dt
  std::vector<Vec3> stage_external, end_external;  // external forces at a stage, at the step's end
  std::vector<double> power;                       // per particle: the external forces' power, the stages weighted
};

void rk4_step(const Model& m, State& st, contact::Workspace& c, Rk4Scratch& s);

}  // namespace fracdem::integrate
