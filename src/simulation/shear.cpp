#include "simulation/shear.hpp"

#include <algorithm>

#include "neighbor/box.hpp"
#include "simulation/pair_force.hpp"

namespace fracdem::shear {

double power(const Model& m, const State& st, Scratch& s) {
  if (s.ready) return s.power;
  const neighbor::Box box = neighbor::Box::of(m).at(st.time);
  const Contacts& ct = st.contacts;
  const Particles& P = st.particles;
  s.through.clear();
  for (std::size_t k = 0; k < ct.capacity(); ++k) {
    if (!ct.is_live(k) || !ct.touching(k) || ct.j[k] < 0) continue;
    if (box.image_of(P.x[ct.i[k]], P.x[ct.j[k]]) != 0)
      s.through.emplace_back(P.id[ct.i[k]], P.id[ct.j[k]], static_cast<std::int32_t>(k));
  }
  std::sort(s.through.begin(), s.through.end());
  double sum = 0.0;
  for (const auto& [a, b, k] : s.through) {
    const Vec3 &xi = P.x[ct.i[k]], &xj = P.x[ct.j[k]];
    sum -= box.image_of(xi, xj) * box.speed * detail::force_on_j(m, ct, k, box.separation(xi, xj))[box.flow];
  }
  s.power = sum, s.ready = true;
  return sum;
}

void account(const Model& m, State& st, Scratch& s, double p0) {
  s.ready = false;
  st.external_work += 0.5 * m.dt * (p0 + power(m, st, s));
}

}  // namespace fracdem::shear
