#pragma once
// Velocity Verlet: its step, and the scratch only it uses. A failed step throws UnstableError
// with the State as it was.
#include <vector>

#include "contact/workspace.hpp"
#include "fracdem/model.hpp"
#include "fracdem/state.hpp"

namespace fracdem::integrate {

/// What one block of rows found in Verlet's own passes over particles (kick and drift, the
/// closing kick), merged in block order.
struct KickBlock {
  bool moved = false;        // some particle moved more than skin / 2 since the list was built
  double reach = 0.0;        // the largest displacement of a particle over the step, m
  bool nonfinite = false;    // some particle ends the step with a non-finite x, v or w
  bool split_moved = false;  // (a split run: SplitHooks::moved)
};

struct VerletScratch {
  std::vector<Vec3> predicted;             // with damping: the velocity predicted at the step's end
  std::vector<Vec3> external0, external1;  // external forces at the step's start and end (listed body forces)
  std::vector<KickBlock> kicks;
};

void verlet_step(const Model& m, State& st, contact::Workspace& c, VerletScratch& s);

}  // namespace fracdem::integrate
