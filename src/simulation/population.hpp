#pragma once
// Changes to the particle set between steps: removal behind planes, insertion (pouring), and the
// re-sort of the particles in memory along a space-filling curve. Each keeps ids stable and
// leaves the cache to be rebuilt from the State.
#include <cstdint>
#include <vector>

#include "fracdem/model.hpp"
#include "fracdem/state.hpp"
#include "neighbor/box.hpp"
#include "neighbor/grid.hpp"

namespace fracdem::detail {
struct Cache;  // simulation/cache.hpp
}

namespace fracdem::population {

/// A counter-based generator: the u-th uniform of draw `key` for seed `seed`, in [0, 1). Stateless,
/// so a resumed run draws exactly what an uninterrupted one would.
double uniform(std::uint64_t seed, std::uint64_t key, std::uint64_t u);

/// After a successful step: remove particles behind the model's remove planes, insert those the
/// inserters have due, and re-sort every Model::sort_every steps.
void after_step(const Model& m, State& st, detail::Cache& c);

/// Remove the particles with flag[i] != 0; their contacts end at the State's time.
void remove(const Model& m, State& st, detail::Cache& c, const std::vector<std::uint8_t>& flag);

/// Re-sort the particles along a Morton curve through the cells of the interaction range.
void sort(const Model& m, State& st, detail::Cache& c);
/// Take the particles with flag[i] != 0 out of the State with every contact they are in, logging
/// and counting nothing (remove() logs the ends and counts the removals first); the rest keep
/// their order.
void take_out(State& st, detail::Cache& c, const std::vector<std::uint8_t>& flag);
/// Put the particles in the order `from` (from[k]: the index now of the particle to be at k; a
/// permutation), their contacts with them. Results do not depend on the order.
void reorder(State& st, detail::Cache& c, const std::vector<std::int32_t>& from);

/// What a sphere at x with radius r would overlap: an empty string if nothing, else what.
/// `extra` are spheres (x, r) not yet in the State. `grid` is built over the State's particles
/// with `width` >= the largest interaction range, or is null (then every particle is checked).
struct Placement {
  const Model& m;
  const State& st;
  const neighbor::Box& box;
  const neighbor::Grid* grid;
  std::vector<std::pair<Vec3, double>> extra;
  bool overlaps(const Vec3& x, double r) const;
};

/// Add one particle to the State (the State's time; its force the external force then).
std::int32_t append(const Model& m, State& st, const Vec3& x, const Vec3& v, double r, double mass,
                    std::int32_t material);

}  // namespace fracdem::population
