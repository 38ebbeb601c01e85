// Energy, momentum, contacts and clusters (docs/model.md, "Energy": kinetic energy + work of contact
// forces - work of external forces is conserved to the integrator's accuracy; particles that enter
// or leave bring or take their kinetic energy).
#include <algorithm>
#include <cmath>
#include <numeric>

#include "contact/friction.hpp"
#include "contact/state_geometry.hpp"
#include "core/exact_sum.hpp"
#include "fracdem/simulation.hpp"
#include "neighbor/box.hpp"
#include "simulation/pair_force.hpp"

namespace fracdem {
namespace {
// union-find over particle-particle contacts that touch now: parent[i] leads to i's cluster's root
struct Union {
  std::vector<std::int32_t> parent;
  explicit Union(const State& state) : parent(state.particles.size()) {
    const Contacts& ct = state.contacts;
    std::iota(parent.begin(), parent.end(), 0);
    for (std::size_t k = 0; k < ct.capacity(); ++k) {
      if (!ct.is_live(k) || ct.j[k] < 0 || !ct.touching(k)) continue;
      const std::int32_t a = root(ct.i[k]), b = root(ct.j[k]);
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  }
  std::int32_t root(std::int32_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  }
};

// how many clusters (two particles or more) there are, without listing them (a summary of 10^5
// particles: 5 bytes per particle, where the lists take 45)
std::int64_t cluster_count(const State& state) {
  Union u(state);
  std::vector<std::uint8_t> shared(u.parent.size(), 0);  // per root: another particle leads to it
  std::int64_t count = 0;
  for (std::size_t i = 0; i < u.parent.size(); ++i)
    if (const std::int32_t r = u.root(static_cast<std::int32_t>(i)); r != static_cast<std::int32_t>(i) && !shared[r])
      shared[r] = 1, ++count;
  return count;
}
}  // namespace

std::vector<std::vector<std::int64_t>> clusters(const Model& /*model*/, const State& state) {
  const Particles& P = state.particles;
  Union u(state);
  const auto root = [&](std::int32_t a) { return u.root(a); };
  std::vector<std::vector<std::int64_t>> groups(P.size());
  for (std::size_t i = 0; i < P.size(); ++i) groups[root(static_cast<std::int32_t>(i))].push_back(P.id[i]);
  std::vector<std::vector<std::int64_t>> out;
  for (auto& g : groups)
    if (g.size() > 1) {
      std::sort(g.begin(), g.end());
      out.push_back(std::move(g));
    }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.front() < b.front(); });
  return out;
}

Diagnostics diagnostics(const Model& model, const State& state) {
  Diagnostics d;
  const Particles& P = state.particles;
  d.time = state.time;
  d.particles = static_cast<std::int64_t>(P.size());
  // (every sum exact: the same bits whatever the particles' and contacts' places in memory)
  core::ExactSum kinetic, momentum[3], contact_work, external_work;
  contact_work += state.contact_work, external_work += state.external_work;
  for (std::size_t i = 0; i < P.size(); ++i) {
    kinetic += P.kinetic(i);
    contact_work += P.contact_work[i], external_work += P.external_work[i];
    const Vec3 p = P.v[i] * P.mass[i];
    for (int a = 0; a < 3; ++a) momentum[a] += p[a];
  }
  d.kinetic = kinetic.value();
  d.momentum = {momentum[0].value(), momentum[1].value(), momentum[2].value()};
  d.contact_work = contact_work.value();
  d.external_work = external_work.value();
  d.energy_error = d.kinetic + state.removed_kinetic + d.contact_work - d.external_work - state.initial_kinetic -
                   state.inserted_kinetic;
  d.energy_scale = d.kinetic + state.removed_kinetic + std::abs(d.contact_work) + std::abs(d.external_work) +
                   state.initial_kinetic + state.inserted_kinetic;
  const Contacts& ct = state.contacts;
  for (std::size_t k = 0; k < ct.capacity(); ++k) d.contacts += ct.is_live(k) && ct.touching(k);
  if (model.domain.bounded) {
    const neighbor::Box box = neighbor::Box::of(model).at(state.time);
    double volume = 1.0;
    for (int a = 0; a < model.dim; ++a) volume *= model.domain.length()[a];
    core::ExactSum s[3][3];
    for (std::size_t k = 0; k < ct.capacity(); ++k) {
      if (!ct.is_live(k) || !ct.touching(k) || ct.j[k] < 0) continue;
      const Vec3 l = box.separation(P.x[ct.i[k]], P.x[ct.j[k]]);
      const Vec3 f = detail::force_on_j(model, ct, k, l);
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) s[a][b] += 0.5 * (f[a] * l[b] + f[b] * l[a]) / volume;
    }
    d.stress = {s[0][0].value(), s[1][1].value(), s[2][2].value(), s[1][2].value(), s[0][2].value(), s[0][1].value()};
    if (box.sheared()) {
      // the kinetic part: the velocities less the shear flow's at each particle's place
      const int fl = box.flow, g = box.gradient;
      const double middle = box.lower[g] + 0.5 * box.len[g], rate = model.domain.shear.rate;
      core::ExactSum k[3][3];
      for (std::size_t i = 0; i < P.size(); ++i) {
        Vec3 c = P.v[i];
        c[fl] -= rate * (P.x[i][g] - middle);
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b) k[a][b] += P.mass[i] * c[a] * c[b] / volume;
      }
      d.kinetic_stress = {k[0][0].value(), k[1][1].value(), k[2][2].value(),
                          k[1][2].value(), k[0][2].value(), k[0][1].value()};
    }
  }
  d.clusters = cluster_count(state);
  return d;
}

std::vector<ContactForce> contact_forces(const Model& m, const State& st) {
  const Contacts& ct = st.contacts;
  const Particles& P = st.particles;
  const neighbor::Box box = neighbor::Box::of(m).at(st.time);
  std::vector<ContactForce> out;
  for (const auto k : ct.ordered()) {
    if (!ct.touching(k)) continue;
    const std::int32_t i = ct.i[k], j = ct.j[k];
    ContactForce f;
    f.i = P.id[i];
    f.normal = ct.force(k);
    f.xi = P.x[i];
    const double d = ct.overlap(k);
    f.overlap = d, f.begin = ct.t_begin[k];
    if (j >= 0) {
      f.j = P.id[j];
      const Vec3 sep = box.separation(P.x[i], P.x[j]);
      const double len = norm(sep);
      const Vec3 e = len > 0.0 ? sep * (1.0 / len) : Vec3{1.0, 0.0, 0.0};
      f.point = P.x[i] + e * (P.radius[i] - 0.5 * d);
      f.xj = P.x[i] + sep;  // the partner's image next to i
    } else {
      f.j = j;
      f.point = contact::state_wall_contact(m, st, P.x, P.v, st.time, k).point;
      f.xj = f.point;
    }
    if (m.rotation) f.tangential = contact::at3(contact::friction_half(m, ct, k, ct.parity) + laws::friction::kFt);
    if (m.vector_offset >= 0) f.tangential += contact::committed_off_normal(m, ct, k);  // (the vector overlap's)
    out.push_back(f);
  }
  std::sort(out.begin(), out.end(),
            [](const auto& a, const auto& b) { return std::pair(a.i, a.j) < std::pair(b.i, b.j); });
  return out;
}

}  // namespace fracdem
