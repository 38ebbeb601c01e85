#include "neighbor/order.hpp"

#include <algorithm>

namespace fracdem::neighbor {
namespace {
// spread the low 21 bits of v to every third bit
std::uint64_t spread(std::uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffull;
  v = (v | v << 16) & 0x1f0000ff0000ffull;
  v = (v | v << 8) & 0x100f00f00f00f00full;
  v = (v | v << 4) & 0x10c30c30c30c30c3ull;
  v = (v | v << 2) & 0x1249249249249249ull;
  return v;
}
}  // namespace

std::uint64_t morton(std::uint32_t x, std::uint32_t y, std::uint32_t z) {
  return spread(x) | spread(y) << 1 | spread(z) << 2;
}

void spatial_order(const Box& box, const std::vector<Vec3>& x, double cell_width, Grid& grid,
                   std::vector<std::pair<std::uint64_t, std::int32_t>>& keys, std::vector<std::int32_t>& from) {
  grid.build(box, x, cell_width);
  const std::size_t n = x.size();
  keys.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    keys[i] = {morton(static_cast<std::uint32_t>(grid.coord(x[i], 0)), static_cast<std::uint32_t>(grid.coord(x[i], 1)),
                      static_cast<std::uint32_t>(grid.coord(x[i], 2))),
               static_cast<std::int32_t>(i)};
  std::sort(keys.begin(), keys.end());  // the index breaks ties: a deterministic order
  from.resize(n);
  for (std::size_t k = 0; k < n; ++k) from[k] = keys[k].second;
}

}  // namespace fracdem::neighbor
