// Whether a State could be a run's (a checkpoint read back passes here before it steps).
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "fmt/core.h"
#include "fracdem/simulation.hpp"
#include "neighbor/box.hpp"

namespace fracdem {

std::string inconsistency(const Model& m, const State& st) {
  const Particles& P = st.particles;
  const Contacts& ct = st.contacts;
  const neighbor::Box box = neighbor::Box::of(m).at(st.time);  // (Lees-Edwards: the images where they are now)
  std::vector<std::pair<std::int32_t, std::int32_t>> pairs;
  pairs.reserve(ct.size());
  for (std::size_t k = 0; k < ct.capacity(); ++k) {
    if (!ct.is_live(k)) continue;
    const std::int32_t i = ct.i[k], j = ct.j[k];
    pairs.emplace_back(i, j);
    if (j < 0) continue;
    // a contact is touching, or released and not yet eps apart: its pair is within reach of the
    // neighbour list (half a skin beyond touching is far more than any contact comes)
    const Vec3 d = box.separation(P.x[i], P.x[j]);
    const double reach = P.radius[i] + P.radius[j] + 0.5 * m.skin + m.eps;
    if (dot(d, d) > reach * reach)
      return fmt::format(
          "the contact of particles {} and {} joins particles {:.3g} m apart, beyond touching ({:.3g} m)", P.id[i],
          P.id[j], std::sqrt(dot(d, d)), P.radius[i] + P.radius[j]);
  }
  std::sort(pairs.begin(), pairs.end());
  if (const auto dup = std::adjacent_find(pairs.begin(), pairs.end()); dup != pairs.end())
    return fmt::format("particle {} has two contacts with the same partner", P.id[dup->first]);
  return {};
}

}  // namespace fracdem
