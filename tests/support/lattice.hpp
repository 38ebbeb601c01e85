#pragma once
// The peers' grains (d = 2.8 mm, m = 1.35e-5 kg) on a cubic lattice of n^3 sites in a periodic
// cube, with velocities uniform in [-v, v] per component: a gas whose contacts begin and end every
// step (touching at spacing 1: 1.5 contacts per particle begin at once), under the peers'
// spring-dashpot (k = 6669 N/m, c = 0.01422 N s/m), dt = 2e-6 s.
#include <random>

#include "fracdem/simulation.hpp"

namespace fracdem::testing {

inline Spec lattice_gas(int n, double spacing, double v, std::uint64_t seed,
                        laws::Kind law = laws::Kind::SpringDashpot) {
  Spec s;
  s.dimension = 3;
  s.step = 2e-6;
  s.contact.kind = law;
  s.contact.stiffness = 6669.0;
  s.contact.damping = 0.01422;
  const double d = 0.0028, a = spacing * d, L = n * a;
  s.domain = DomainSpec{{0, 0, 0}, {L, L, L}, {true, true, true}};
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-v, v);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k)
        s.particles.push_back({0.5 * d,
                               1.35e-5,
                               "grain",
                               {(i + 0.5) * a, (j + 0.5) * a, (k + 0.5) * a},
                               {u(rng), u(rng), u(rng)},
                               {},
                               std::nullopt});
  return s;
}

}  // namespace fracdem::testing
