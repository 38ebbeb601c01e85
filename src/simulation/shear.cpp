#include "simulation/shear.hpp"

#include "neighbor/box.hpp"
#include "simulation/pair_force.hpp"

namespace fracdem::shear {

core::ExactSum power_terms(const Model& m, const State& st) {
  core::ExactSum sum;  // (exact: the same bits in any order of the contacts, shared out in any way)
  if (!m.domain.shear.on()) return sum;
  const neighbor::Box box = neighbor::Box::of(m).at(st.time);
  const Contacts& ct = st.contacts;
  const Particles& P = st.particles;
  for (std::size_t k = 0; k < ct.capacity(); ++k) {
    if (!ct.is_live(k) || !ct.touching(k) || ct.j[k] < 0 || !st.owns(ct.i[k])) continue;
    const Vec3 &xi = P.x[ct.i[k]], &xj = P.x[ct.j[k]];
    if (const int n = box.image_of(xi, xj); n != 0)
      sum += -n * box.speed * detail::force_on_j(m, ct, k, box.separation(xi, xj))[box.flow];
  }
  return sum;
}

double power(const Model& m, const State& st, Scratch& s) {
  if (s.ready) return s.power;
  s.power = power_terms(m, st).value(), s.ready = true;
  return s.power;
}

void account(const Model& m, State& st, Scratch& s, double p0) {
  s.ready = false;
  st.external_work += 0.5 * m.dt * (p0 + power(m, st, s));
}

}  // namespace fracdem::shear
