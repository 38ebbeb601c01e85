// The processes' subdomains (domain/bricks.hpp).
#include "domain/bricks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "fmt/core.h"

namespace fracdem::domain {

std::array<int, 3> Bricks::coords(int rank) const {
  return {rank % counts[0], (rank / counts[0]) % counts[1], rank / (counts[0] * counts[1])};
}

Vec3 Bricks::wrap(const Vec3& x) const {
  Vec3 y = x;
  for (int a = 0; a < 3; ++a)
    if (periodic[a]) {
      const double len = upper[a] - lower[a];
      y[a] -= std::floor((y[a] - lower[a]) / len) * len;
    }
  return y;
}

int Bricks::rank_of(const Vec3& x) const {
  if (!tree.empty()) {
    const Vec3 y = wrap(x);
    int node = 0;
    while (tree[node].axis >= 0) node = y[tree[node].axis] < tree[node].at ? tree[node].below : tree[node].above;
    return tree[node].below;
  }
  std::array<int, 3> c{};
  for (int a = 0; a < 3; ++a) {
    if (counts[a] == 1) continue;
    const double len = upper[a] - lower[a];
    double s = (x[a] - lower[a]) / len;
    if (periodic[a]) s -= std::floor(s);
    // (clamped as a double: a position far out, infinite or NaN, goes to an outer brick)
    const double cell = std::floor(s * counts[a]);
    c[a] = cell >= 1.0 ? std::min(static_cast<int>(std::min(cell, 1e9)), counts[a] - 1) : 0;
  }
  return rank_at(c);
}

// (a periodic axis's bricks tile its box; elsewhere the outermost reach to infinity)
double Bricks::from(int rank, int a) const {
  if (!tree.empty()) return lo[rank][a];
  const int c = coords(rank)[a];
  if (c == 0 && !periodic[a]) return -std::numeric_limits<double>::infinity();
  return lower[a] + (upper[a] - lower[a]) * c / counts[a];
}

double Bricks::to(int rank, int a) const {
  if (!tree.empty()) return hi[rank][a];
  const int c = coords(rank)[a];
  if (c == counts[a] - 1 && !periodic[a]) return std::numeric_limits<double>::infinity();
  return lower[a] + (upper[a] - lower[a]) * (c + 1) / counts[a];
}

std::optional<Bricks> bricks_for(const Model& m, const std::vector<Vec3>& x, int n,
                                 const std::optional<std::array<int, 3>>& given, std::string& why) {
  Bricks b;
  // the region: the domain's box where it has one, else the positions' extent (at least a
  // hair wide, so that every cut has a place)
  for (int a = 0; a < 3; ++a) {
    b.periodic[a] = m.domain.bounded && m.domain.periodic[a];
    // (a bounded axis that is not periodic is cut across the particles too: a bed fills the
    // bottom of its box, and even cuts of the box would leave the bricks above it empty)
    if (m.domain.bounded && (b.periodic[a] || (x.empty() && m.inserters.empty()))) {
      b.lower[a] = m.domain.lower[a], b.upper[a] = m.domain.upper[a];
      continue;
    }
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const Vec3& p : x) lo = std::min(lo, p[a]), hi = std::max(hi, p[a]);
    for (const Inserter& in : m.inserters)  // (where particles will come)
      if (a < m.dim) lo = std::min(lo, in.lower[a]), hi = std::max(hi, in.upper[a]);
    if (!(lo <= hi)) lo = hi = 0.0;
    const double pad = std::max(1e-9, 1e-9 * (std::abs(lo) + std::abs(hi)));
    b.lower[a] = lo - pad, b.upper[a] = hi + pad;
  }
  if (n < 1) {
    why = fmt::format("{} processes", n);
    return std::nullopt;
  }
  if (given) {
    const auto& g = *given;
    const std::int64_t bricks = std::int64_t{g[0]} * g[1] * g[2];
    if (g[0] < 1 || g[1] < 1 || g[2] < 1 || bricks != n) {
      why = fmt::format("the decomposition {} x {} x {} is {} bricks, for {} processes", g[0], g[1], g[2], bricks, n);
      return std::nullopt;
    }
    for (int a = m.dim; a < 3; ++a)
      if (g[a] != 1) {
        why = fmt::format("the decomposition cuts axis {} of a {}-D model", "xyz"[a], m.dim);
        return std::nullopt;
      }
    b.counts = g;
    return b;
  }
  // the least surface of one brick, L_x L_y / (p_x p_y) + ..., over every factorisation
  const Vec3 len = b.upper - b.lower;
  double best = std::numeric_limits<double>::infinity();
  for (int px = 1; px <= n; ++px) {
    if (n % px) continue;
    for (int py = 1; py <= n / px; ++py) {
      if ((n / px) % py) continue;
      const int pz = n / px / py;
      if ((m.dim < 2 && py > 1) || (m.dim < 3 && pz > 1)) continue;
      const double lx = len[0] / px, ly = len[1] / py, lz = len[2] / pz;
      const double area = m.dim == 1 ? 0.0 : m.dim == 2 ? lx + ly : lx * ly + ly * lz + lx * lz;
      if (area < best * (1 - 1e-12)) best = area, b.counts = {px, py, pz};
    }
  }
  return b;
}

}  // namespace fracdem::domain
