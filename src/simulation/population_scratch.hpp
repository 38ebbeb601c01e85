#pragma once
// What the particle set's changes (simulation/population.cpp) work in besides the neighbour list's
// cells, which they bin into: the re-sort's keys, the permutation and its inverse, the places a
// permutation has filled, the removal flags. Arrays grow but never shrink.
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "core/exact_sum.hpp"
#include "fracdem/vec.hpp"

namespace fracdem::population {

/// What changes to the particle set carry in and out (the kinetic energy of the particles inserted
/// and removed, the removed ones' work integrals), summed exactly until settled into the State's
/// integrals (population::settle): the same bits however the particles are shared out.
struct Carried {
  core::ExactSum removed_kinetic, contact_work, external_work, inserted_kinetic;
};

/// What a run split between processes hooks into insertion (empty on one process).
struct SplitHooks {
  // each flag made true where any process's is: whether a try overlaps a particle somewhere
  std::function<void(std::vector<std::uint8_t>&)> any;
  // whether a particle placed at x belongs to this process
  std::function<bool(const Vec3&)> keeps;
};

struct Scratch {
  std::vector<std::pair<std::uint64_t, std::int32_t>> keys;  // the re-sort's curve keys
  std::vector<std::int32_t> from;                            // the new order: from[k] the old index of place k
  std::vector<std::int32_t> where;                           // its inverse: where[old] the new index, or -1 (removed)
  std::vector<std::uint8_t> done;                            // the places a permutation in place has filled
  std::vector<std::uint8_t> removed;                         // per particle: 1 if it leaves now
  // a split run's insertion: per try of the particles due, what is known (0 nothing, 1 free, 2 on
  // a particle), the tries asked about, and the answers
  std::vector<std::uint8_t> tries;
  std::vector<std::pair<std::int64_t, int>> asked;
  std::vector<std::uint8_t> hit;
  Carried carried;  // since the last settle
  SplitHooks split;
};

}  // namespace fracdem::population
