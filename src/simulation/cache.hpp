#pragma once
// What a step works in besides the State (State::cache): the contact passes' workspace (the
// neighbour list, the wall slots, the passes' scratch) and each stage's own scratch. Arrays grow
// but never shrink (MuJoCo's arena habit), so a step in steady state does not allocate. Nothing
// here is part of the results: it is rebuilt from the State after a resume, a re-sort or a change
// of the particle set.
#include "contact/workspace.hpp"
#include "eventdriven/scratch.hpp"
#include "integrate/rk4.hpp"
#include "integrate/verlet.hpp"
#include "simulation/population_scratch.hpp"
#include "simulation/shear.hpp"

namespace fracdem::detail {

struct Cache {
  contact::Workspace contact;  // what describes the State (box, list, wall slots), the passes' scratch
  integrate::VerletScratch verlet;
  integrate::Rk4Scratch rk4;
  eventdriven::Scratch eventdriven;
  population::Scratch population;
  shear::Scratch shear;
};

}  // namespace fracdem::detail
