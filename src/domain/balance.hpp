#pragma once
// The load of a split run's processes, and bricks cut to even it (recursive coordinate bisection).
// A particle's load is what a step reads and writes for it: its own arrays and neighbours, and each
// contact it is in with that contact's fractional memory (kilobytes for an old direct history), so
// a process holding old cohesive clusters gets fewer particles. Where the cuts lie never changes
// the results (the same bits for any split), only how evenly the processes share the work.
//
// Every call is collective.
#include <cstdint>
#include <vector>

#include "comm/comm.hpp"
#include "domain/bricks.hpp"
#include "fracdem/model.hpp"
#include "fracdem/state.hpp"

namespace fracdem::domain {

/// Each owned particle's load, in doubles a step touches: 64 for the particle, and for each
/// contact it is in 16 and its fractional memory's doubles.
std::vector<std::int64_t> loads(const Model& m, const State& st);

/// The most loaded process's load over the mean (1: even; 1 on one process).
double imbalance(const comm::Comm& comm, const std::vector<std::int64_t>& load);

/// Bricks for the processes of `comm` cut by recursive coordinate bisection of the owned particles'
/// loads: the ranks halved at each level, each half's region cut across its longest side where the
/// load below is that half's share (within 2^-40 of the side). The region: `grid`'s on its periodic
/// axes, elsewhere the particles' extent with the insertion regions (outer bricks reach to infinity).
Bricks bisect(const comm::Comm& comm, const Model& m, const State& st, const std::vector<std::int64_t>& load,
              const Bricks& grid);

}  // namespace fracdem::domain
