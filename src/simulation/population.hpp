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
#include "simulation/population_scratch.hpp"

namespace fracdem::detail {
struct Cache;  // simulation/cache.hpp
}

namespace fracdem::population {

/// A counter-based generator: the u-th uniform of draw `key` for seed `seed`, in [0, 1). Stateless,
/// so a resumed run draws exactly what an uninterrupted one would.
double uniform(std::uint64_t seed, std::uint64_t key, std::uint64_t u);

/// After a successful step: remove particles behind the model's remove planes, insert those the
/// inserters have due, and re-sort every Model::sort_every steps. Its parts, in this order:
void after_step(const Model& m, State& st, detail::Cache& c);
/// Remove the particles behind a remove plane, or outside the domain where they may leave (what
/// they carry out: into the scratch's Carried, as insert_due's newcomers' in).
void remove_due(const Model& m, State& st, detail::Cache& c);
/// Throw LeftDomainError naming the smallest id among the owned particles outside a fenced domain
/// (domain.outside: stop).
void check_outside(const Model& m, const State& st);
/// Insert the particles the inserters have due (in a split run: the same draws on every process,
/// each keeping those in its bricks, before its ghosts).
void insert_due(const Model& m, State& st, detail::Cache& c);

/// Remove the particles with flag[i] != 0; their contacts end at the State's time. What they carry
/// out goes into the scratch's Carried (settled by the next after_step, or by settle).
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
  bool on_particle(const Vec3& x, double r) const;        // a particle of the State
  bool on_placed_or_wall(const Vec3& x, double r) const;  // one of `extra`, or a wall
};

/// Add one particle to the State (the State's time; its force the external force then); its
/// kinetic energy into `carried`.
std::int32_t append(const Model& m, State& st, const Vec3& x, const Vec3& v, double r, double mass,
                    std::int32_t material, Carried& carried);

/// Add what the changes carried to the State's integrals, and clear it.
void settle(State& st, Carried& carried);

}  // namespace fracdem::population
