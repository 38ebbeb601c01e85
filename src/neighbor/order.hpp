#pragma once
// A space-filling order of the particles: sorted along a Morton (Z-order) curve through the cells
// of a grid, so that particles near in space are near in memory and the pair loops stream
// through it (Box2D and HOOMD keep particles in cell order for the same reason).
#include <cstdint>
#include <utility>
#include <vector>

#include "neighbor/box.hpp"
#include "neighbor/grid.hpp"

namespace fracdem::neighbor {

/// from[k] = the index of the particle that goes to place k. Deterministic: ties in cell keep
/// their current order.
void spatial_order(const Box& box, const std::vector<Vec3>& x, double cell_width, Grid& grid,
                   std::vector<std::pair<std::uint64_t, std::int32_t>>& keys, std::vector<std::int32_t>& from);

/// The Morton code of cell coordinates (21 bits each).
std::uint64_t morton(std::uint32_t x, std::uint32_t y, std::uint32_t z);

}  // namespace fracdem::neighbor
