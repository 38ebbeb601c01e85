#include "simulation/forces.hpp"

#include <algorithm>
#include <cmath>

#include "core/parallel.hpp"
#include "neighbor/pairs.hpp"

namespace fracdem::detail {

void external_forces(const Model& m, double t, const std::vector<Vec3>& x, const std::vector<Vec3>& /*v*/,
                     std::vector<Vec3>& f) {
  const std::size_t n = x.size();
  f.resize(n);
  core::parallel_for(n, m.threads, [&](std::size_t i) { f[i] = m.gravity * m.mass[i]; });
  for (const auto& b : m.body_forces) {
    const Vec3 F = b.at(t);
    if (b.particles.empty())
      core::parallel_for(n, m.threads, [&](std::size_t i) { f[i] += F; });
    else
      for (auto i : b.particles) f[i] += F;
  }
}

std::vector<std::tuple<std::int32_t, std::int32_t, double>> initial_overlaps(const Model& m,
                                                                             const std::vector<Vec3>& x) {
  std::vector<neighbor::Pair> pairs;
  neighbor::cell_pairs(m, x, 0.0, pairs);
  std::vector<std::tuple<std::int32_t, std::int32_t, double>> out;
  for (const auto& p : pairs) {
    const double d = norm(neighbor::separation(m, x[p.i], x[p.j]));
    out.emplace_back(p.i, p.j, m.radius[p.i] + m.radius[p.j] - d);
  }
  return out;
}

Geometry pair_geometry(double ri, double rj, const Vec3& rel, const Vec3& relv) {
  Geometry g;
  const double d = norm(rel);
  g.e = d > 0.0 ? rel * (1.0 / d) : Vec3{1.0, 0.0, 0.0};
  g.overlap = ri + rj - d;
  g.rate = -dot(relv, g.e);
  return g;
}

Geometry wall_geometry(const Wall& w, double t, double ri, const Vec3& x, const Vec3& v) {
  Geometry g;
  const Vec3 p = w.point + w.offset(t);
  g.overlap = ri - dot(x - p, w.normal);
  g.rate = -dot(v - w.velocity(t), w.normal);
  g.e = -w.normal;
  return g;
}

double law_force(const Model& m, const ContactTable& table, const Contact& c, const Geometry& g, double h) {
  const Interaction& in = m.interactions[c.law];
  switch (in.kind) {
    case laws::Kind::Fractional:
      // at the newest committed sample itself the force is the committed one (0 for a new contact)
      if (!(h > 0.0)) return c.force;
      return laws::Fractional{c.coef[0]}.force(in.caputo->evaluate(table.history_of(c), h, g.overlap));
    case laws::Kind::SpringDashpot:
      return laws::SpringDashpot{c.coef[0], c.coef[1]}.force(g.overlap, g.rate);
    case laws::Kind::Hertz:
      return laws::Hertz{c.coef[0], c.coef[1]}.force(std::max(g.overlap, 0.0), g.rate);
    case laws::Kind::WaltonBraun:
      return laws::WaltonBraun{c.coef[0], c.coef[1]}.force(g.overlap, std::max(c.peak, g.overlap));
  }
  return 0.0;
}

double contact_force(const Model& m, const ContactTable& table, const Contact& c, const Geometry& g, double h) {
  return c.released == Contact::kTouching ? law_force(m, table, c, g, h) : 0.0;
}

}  // namespace fracdem::detail
