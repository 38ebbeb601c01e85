#pragma once
// The work of Lees-Edwards shear (docs/model.md, "Lees-Edwards shear"): the images sliding past
// the box's gradient faces do work on the particles through the contacts that join a particle to
// an image, and through the boost of a particle wrapped through a face (the integrators count
// that one). The energy balance counts both as external work.
#include "core/exact_sum.hpp"
#include "fracdem/model.hpp"
#include "fracdem/state.hpp"

namespace fracdem::shear {

struct Scratch {
  bool ready = false;  // `power` is the State's
  double power = 0.0;  // W, at the State's time
};

/// The power through the gradient faces' contacts at the State's time (W): -n f_flow speed, n the
/// image's, summed exactly over the contacts whose lower id's particle this process owns (every
/// one, on one process; a split run sums the processes' sums).
core::ExactSum power_terms(const Model& m, const State& st);

/// power_terms' value, kept until the State changes.
double power(const Model& m, const State& st, Scratch& s);

/// After a step begun with power p0: the trapezoid's work over it into the State's external work.
void account(const Model& m, State& st, Scratch& s, double p0);

}  // namespace fracdem::shear
