#pragma once
// The work of Lees-Edwards shear (docs/model.md, "Lees-Edwards shear"): the images sliding past
// the box's gradient faces do work on the particles through the contacts that join a particle to
// an image, and through the boost of a particle wrapped through a face (the integrators count
// that one). The energy balance counts both as external work.
#include <cstdint>
#include <tuple>
#include <vector>

#include "fracdem/model.hpp"
#include "fracdem/state.hpp"

namespace fracdem::shear {

struct Scratch {
  bool ready = false;                                                         // `power` is the State's
  double power = 0.0;                                                         // W, at the State's time
  std::vector<std::tuple<std::int64_t, std::int64_t, std::int32_t>> through;  // (id, id, slot) per contact
};

/// The power through the gradient faces' contacts at the State's time (W): -n f_flow speed summed
/// in the partners' id order (the same bits whatever the memory order), n the image's.
double power(const Model& m, const State& st, Scratch& s);

/// After a step begun with power p0: the trapezoid's work over it into the State's external work.
void account(const Model& m, State& st, Scratch& s, double p0);

}  // namespace fracdem::shear
