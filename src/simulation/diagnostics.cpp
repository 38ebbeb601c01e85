// Energy, momentum, contacts and clusters (MODEL.md section 6: kinetic energy + work of contact
// forces - work of external forces is conserved to the integrator's accuracy).
#include <algorithm>
#include <numeric>

#include "fracdem/simulation.hpp"

namespace fracdem {

std::vector<std::vector<std::int32_t>> clusters(const Model& model, const State& state) {
  // union-find over particle-particle contacts that touch now
  std::vector<std::int32_t> parent(model.size());
  std::iota(parent.begin(), parent.end(), 0);
  const auto root = [&](std::int32_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  for (const Contact& c : state.contacts.contacts) {
    if (c.j < 0 || c.released != Contact::kTouching) continue;
    const std::int32_t a = root(c.i), b = root(c.j);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
  std::vector<std::vector<std::int32_t>> groups(model.size());
  for (std::size_t i = 0; i < model.size(); ++i)
    groups[root(static_cast<std::int32_t>(i))].push_back(static_cast<std::int32_t>(i));
  std::vector<std::vector<std::int32_t>> out;
  for (auto& g : groups)
    if (g.size() > 1) out.push_back(std::move(g));  // members ascending; groups by smallest member
  return out;
}

Diagnostics diagnostics(const Model& model, const State& state) {
  Diagnostics d;
  d.time = state.time;
  for (std::size_t i = 0; i < model.size(); ++i) {
    d.kinetic += 0.5 * model.mass[i] * dot(state.v[i], state.v[i]);
    d.momentum += state.v[i] * model.mass[i];
  }
  d.contact_work = state.contact_work;
  d.external_work = state.external_work;
  d.energy_error = d.kinetic + d.contact_work - d.external_work - state.initial_kinetic;
  for (const Contact& c : state.contacts.contacts) d.contacts += c.released == Contact::kTouching;
  d.clusters = static_cast<std::int64_t>(clusters(model, state).size());
  return d;
}

}  // namespace fracdem
