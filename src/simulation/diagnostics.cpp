// Energy, momentum, contacts and clusters (docs/model.md, "Energy": kinetic energy + work of contact
// forces - work of external forces is conserved to the integrator's accuracy; particles that enter
// or leave bring or take their kinetic energy).
#include <algorithm>
#include <numeric>

#include "fracdem/simulation.hpp"

namespace fracdem {

std::vector<std::vector<std::int64_t>> clusters(const Model& /*model*/, const State& state) {
  // union-find over particle-particle contacts that touch now
  const Particles& P = state.particles;
  const Contacts& ct = state.contacts;
  std::vector<std::int32_t> parent(P.size());
  std::iota(parent.begin(), parent.end(), 0);
  const auto root = [&](std::int32_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  for (std::size_t k = 0; k < ct.capacity(); ++k) {
    if (!ct.is_live(k) || ct.j[k] < 0 || !ct.touching(k)) continue;
    const std::int32_t a = root(ct.i[k]), b = root(ct.j[k]);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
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
  for (std::size_t i = 0; i < P.size(); ++i) {
    d.kinetic += P.kinetic(i);
    d.momentum += P.v[i] * P.mass[i];
  }
  d.contact_work = state.contact_work;
  d.external_work = state.external_work;
  d.energy_error = d.kinetic + state.removed_kinetic + d.contact_work - d.external_work - state.initial_kinetic -
                   state.inserted_kinetic;
  const Contacts& ct = state.contacts;
  for (std::size_t k = 0; k < ct.capacity(); ++k) d.contacts += ct.is_live(k) && ct.touching(k);
  d.clusters = static_cast<std::int64_t>(clusters(model, state).size());
  return d;
}

}  // namespace fracdem
