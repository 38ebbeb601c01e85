// The processes' loads and recursive coordinate bisection (domain/balance.hpp).
#include "domain/balance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace fracdem::domain {
namespace {

constexpr std::int64_t kParticle = 64, kContact = 16;
constexpr int kHalvings = 40;  // the cut's search interval halved this often

// the doubles of contact k's fractional memory
std::int64_t memory_doubles(const Contacts& ct, std::size_t k, int components) {
  switch (ct.memory_kind(k)) {
    case Memory::General: {
      std::int64_t n = 0;
      for (int c = 0; c < components; ++c) {
        const fractional::History& h = ct.history_of(k, c);
        n += static_cast<std::int64_t>(2 * h.h.size() + h.soe.size());
      }
      return n;
    }
    case Memory::Young:
    case Memory::Old:
      return 0;  // (added by the caller: the slots' strides)
    case Memory::None:
      break;
  }
  return 0;
}

// one subtree still to cut: its node, its ranks [r0, r1) and its region
struct Open {
  int node, r0, r1;
  Vec3 lo, hi;
};

// the bisection's region: a periodic axis's box (the grid's); elsewhere the extent of the
// particles and the insertion regions
Bricks region(const comm::Comm& comm, const Model& m, const State& st, const Bricks& grid) {
  const Particles& P = st.particles;
  const std::size_t n = st.owned();
  Bricks b;
  b.periodic = grid.periodic;
  std::vector<double> extent(6, -std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a)
      extent[a] = std::max(extent[a], -P.x[i][a]), extent[3 + a] = std::max(extent[3 + a], P.x[i][a]);
  for (const Inserter& in : m.inserters)
    for (int a = 0; a < m.dim; ++a)
      extent[a] = std::max(extent[a], -in.lower[a]), extent[3 + a] = std::max(extent[3 + a], in.upper[a]);
  comm.max(extent);
  for (int a = 0; a < 3; ++a) {
    if (b.periodic[a] || !(-extent[a] <= extent[3 + a])) {
      b.lower[a] = grid.lower[a], b.upper[a] = grid.upper[a];
      continue;
    }
    const double pad = std::max(1e-9, 1e-9 * (std::abs(extent[a]) + std::abs(extent[3 + a])));
    b.lower[a] = -extent[a] - pad, b.upper[a] = extent[3 + a] + pad;
  }
  return b;
}

}  // namespace

std::vector<std::int64_t> loads(const Model& m, const State& st) {
  const Contacts& ct = st.contacts;
  std::vector<std::int64_t> load(st.owned(), kParticle);
  int components = 1;
  for (const auto& in : m.interactions) components = std::max(components, in.components);
  for (std::size_t k = 0; k < ct.capacity(); ++k) {
    if (!ct.is_live(k)) continue;
    std::int64_t w = kContact + memory_doubles(ct, k, components);
    if (ct.has_young(k)) w += static_cast<std::int64_t>(ct.young_stride());
    if (ct.has_old(k)) w += static_cast<std::int64_t>(ct.old_stride() + ct.old_head_stride());
    if (st.owns(ct.i[k])) load[static_cast<std::size_t>(ct.i[k])] += w;
    if (ct.j[k] >= 0 && st.owns(ct.j[k])) load[static_cast<std::size_t>(ct.j[k])] += w;
  }
  return load;
}

double imbalance(const comm::Comm& comm, const std::vector<std::int64_t>& load) {
  std::int64_t mine = 0;
  for (const std::int64_t w : load) mine += w;
  const std::int64_t total = comm.sum(mine);
  const double most = comm.max(static_cast<double>(mine));
  return total > 0 ? most * comm.size() / static_cast<double>(total) : 1.0;
}

Bricks bisect(const comm::Comm& comm, const Model& m, const State& st, const std::vector<std::int64_t>& load,
              const Bricks& grid) {
  const Particles& P = st.particles;
  const std::size_t n = st.owned();
  Bricks b = region(comm, m, st, grid);
  const int ranks = comm.size();
  const double inf = std::numeric_limits<double>::infinity();
  b.lo.assign(static_cast<std::size_t>(ranks), Vec3{});
  b.hi.assign(static_cast<std::size_t>(ranks), Vec3{});
  b.tree.assign(1, {});
  std::vector<Vec3> x(n);
  for (std::size_t i = 0; i < n; ++i) x[i] = b.wrap(P.x[i]);
  std::vector<int> at(n, 0);  // each particle's node
  std::vector<Open> open{{0, 0, ranks, b.lower, b.upper}};
  while (!open.empty()) {
    std::vector<Open> cutting;
    for (const Open& o : open) {
      if (o.r1 - o.r0 > 1) {
        cutting.push_back(o);
        continue;
      }
      b.tree[o.node] = {-1, 0.0, o.r0, 0};  // a leaf: its brick reaches to infinity at an outer side
      for (int a = 0; a < 3; ++a) {
        const bool outer = !b.periodic[a];
        b.lo[o.r0][a] = outer && o.lo[a] == b.lower[a] ? -inf : o.lo[a];
        b.hi[o.r0][a] = outer && o.hi[a] == b.upper[a] ? inf : o.hi[a];
      }
    }
    if (cutting.empty()) break;
    // each subtree's axis (its region's longest side), its particles along it, sorted, with the
    // loads' prefix sums
    const std::size_t nq = cutting.size();
    std::vector<int> axis(nq), q_of(b.tree.size(), -1);
    std::vector<std::vector<std::pair<double, std::int64_t>>> along(nq);
    for (std::size_t q = 0; q < nq; ++q) {
      const Open& o = cutting[q];
      q_of[static_cast<std::size_t>(o.node)] = static_cast<int>(q);
      axis[q] = 0;
      for (int a = 1; a < m.dim; ++a)
        if (o.hi[a] - o.lo[a] > o.hi[axis[q]] - o.lo[axis[q]]) axis[q] = a;
    }
    for (std::size_t i = 0; i < n; ++i)
      if (const int q = q_of[static_cast<std::size_t>(at[i])]; q >= 0) along[q].emplace_back(x[i][axis[q]], load[i]);
    std::vector<std::int64_t> total(nq, 0);
    for (std::size_t q = 0; q < nq; ++q) {
      std::sort(along[q].begin(), along[q].end());
      for (auto& [y, w] : along[q]) w = (total[q] += w);  // (now the load up to and with it)
    }
    comm.sum(total);
    // the cut where the load below is the lower half's share of the ranks: bisection of the side
    std::vector<double> a0(nq), a1(nq);
    for (std::size_t q = 0; q < nq; ++q) a0[q] = cutting[q].lo[axis[q]], a1[q] = cutting[q].hi[axis[q]];
    std::vector<std::int64_t> below(nq);
    for (int it = 0; it < kHalvings; ++it) {
      for (std::size_t q = 0; q < nq; ++q) {
        const double mid = 0.5 * (a0[q] + a1[q]);
        const auto end = std::lower_bound(along[q].begin(), along[q].end(), std::pair(mid, std::int64_t{-1}));
        below[q] = end == along[q].begin() ? 0 : std::prev(end)->second;
      }
      comm.sum(below);
      for (std::size_t q = 0; q < nq; ++q) {
        const Open& o = cutting[q];
        const std::int64_t nl = (o.r1 - o.r0) / 2, nr = o.r1 - o.r0;
        const double mid = 0.5 * (a0[q] + a1[q]);
        (below[q] * nr >= total[q] * nl ? a1[q] : a0[q]) = mid;
      }
    }
    std::vector<Open> next;
    for (std::size_t q = 0; q < nq; ++q) {
      const Open& o = cutting[q];
      const int ax = axis[q], half = o.r0 + (o.r1 - o.r0) / 2;
      const double cut = total[q] > 0 ? a1[q] : 0.5 * (o.lo[ax] + o.hi[ax]);
      const int lower_node = static_cast<int>(b.tree.size()), upper_node = lower_node + 1;
      b.tree.resize(b.tree.size() + 2);
      b.tree[o.node] = {ax, cut, lower_node, upper_node};
      Open lower = o, upper = o;
      lower.node = lower_node, lower.r1 = half, lower.hi[ax] = cut;
      upper.node = upper_node, upper.r0 = half, upper.lo[ax] = cut;
      next.push_back(lower), next.push_back(upper);
    }
    for (std::size_t i = 0; i < n; ++i) {
      const Bricks::Node& node = b.tree[static_cast<std::size_t>(at[i])];
      if (node.axis >= 0) at[i] = x[i][node.axis] < node.at ? node.below : node.above;
    }
    open = std::move(next);
  }
  return b;
}

}  // namespace fracdem::domain
