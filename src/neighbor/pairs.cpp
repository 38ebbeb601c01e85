#include "neighbor/pairs.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace fracdem::neighbor {

namespace {
bool within(const Model& m, const std::vector<Vec3>& x, std::int32_t i, std::int32_t j, double reach) {
  const Vec3 d = separation(m, x[i], x[j]);
  const double r = m.radius[i] + m.radius[j] + reach;
  return dot(d, d) < r * r;
}
}  // namespace

void brute_pairs(const Model& m, const std::vector<Vec3>& x, double reach, std::vector<Pair>& out) {
  out.clear();
  const auto n = static_cast<std::int32_t>(x.size());
  for (std::int32_t i = 0; i < n; ++i)
    for (std::int32_t j = i + 1; j < n; ++j)
      if (within(m, x, i, j, reach)) out.push_back({i, j});
}

void cell_pairs(const Model& m, const std::vector<Vec3>& x, double reach, std::vector<Pair>& out) {
  out.clear();
  const auto n = static_cast<std::int32_t>(x.size());
  if (n < 2) return;
  double rmax = 0.0;
  for (double r : m.radius) rmax = std::max(rmax, r);
  // grid: the domain on periodic axes, the particles' bounding box on the others; cells at least
  // as wide as the interaction range, and no more cells in all than ~4N (sparse systems)
  std::array<double, 3> lo{0, 0, 0}, span{0, 0, 0};
  for (int k = 0; k < m.dim; ++k) {
    if (m.domain.periodic[k]) {
      lo[k] = m.domain.lower[k], span[k] = m.domain.upper[k] - m.domain.lower[k];
    } else {
      double a = std::numeric_limits<double>::infinity(), b = -a;
      for (const auto& p : x) a = std::min(a, p[k]), b = std::max(b, p[k]);
      lo[k] = a, span[k] = b - a;
    }
  }
  std::array<int, 3> cells{1, 1, 1};
  std::array<double, 3> size{1, 1, 1};
  const double max_cells = 4.0 * n + 64.0;
  for (double width = 2.0 * rmax + reach;; width *= 1.25) {
    double total = 1.0;
    for (int k = 0; k < m.dim; ++k) {
      const double len = std::max(span[k], width);
      int c = static_cast<int>(std::min(std::floor(len / width), max_cells));
      c = std::max(c, 1);
      // a periodic axis needs three cells for a stencil without repeats; fewer: one cell
      if (m.domain.periodic[k] && c < 3) c = 1;
      cells[k] = c, size[k] = len / c;
      total *= c;
    }
    if (total <= max_cells) break;
  }
  const auto cell_coord = [&](const Vec3& p, int k) {
    if (k >= m.dim) return 0;
    int c = static_cast<int>(std::floor((p[k] - lo[k]) / size[k]));
    if (m.domain.periodic[k]) c = ((c % cells[k]) + cells[k]) % cells[k];
    return std::clamp(c, 0, cells[k] - 1);
  };
  const std::int64_t ncell = static_cast<std::int64_t>(cells[0]) * cells[1] * cells[2];
  // counting sort of particles into cells (CSR)
  std::vector<std::int32_t> start(ncell + 1, 0), order(n), cell_of(n);
  for (std::int32_t i = 0; i < n; ++i) {
    const int cx = cell_coord(x[i], 0), cy = cell_coord(x[i], 1), cz = cell_coord(x[i], 2);
    cell_of[i] = static_cast<std::int32_t>((static_cast<std::int64_t>(cz) * cells[1] + cy) * cells[0] + cx);
    ++start[cell_of[i] + 1];
  }
  for (std::int64_t c = 0; c < ncell; ++c) start[c + 1] += start[c];
  std::vector<std::int32_t> fill(start.begin(), start.end() - 1);
  for (std::int32_t i = 0; i < n; ++i) order[fill[cell_of[i]]++] = i;

  // each thread takes a contiguous block of i and fills its own list; the blocks are joined in
  // order, so the result is the same sorted list for any thread count
  const int threads = n >= 1024 ? std::max(1, m.threads) : 1;
  std::vector<std::vector<Pair>> blocks(threads);
  const auto search = [&]() {
#ifdef _OPENMP
    const int t = omp_get_thread_num(), nt = omp_get_num_threads();
#else
    const int t = 0, nt = 1;
#endif
    const std::int32_t first = static_cast<std::int32_t>(static_cast<std::int64_t>(n) * t / nt);
    const std::int32_t last = static_cast<std::int32_t>(static_cast<std::int64_t>(n) * (t + 1) / nt);
    std::vector<Pair>& mine = blocks[t];
    std::vector<std::int32_t> neighbours, partners;
    for (std::int32_t i = first; i < last; ++i) {
      const int c0[3] = {cell_coord(x[i], 0), cell_coord(x[i], 1), cell_coord(x[i], 2)};
      // the distinct cells of the stencil around i's cell
      neighbours.clear();
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int d[3] = {dx, dy, dz};
            int c[3];
            bool inside = true;
            for (int k = 0; k < 3; ++k) {
              c[k] = c0[k] + d[k];
              if (k >= m.dim || cells[k] == 1) {
                if (d[k] != 0) inside = false;
                c[k] = 0;
              } else if (m.domain.periodic[k]) {
                c[k] = (c[k] + cells[k]) % cells[k];
              } else if (c[k] < 0 || c[k] >= cells[k]) {
                inside = false;
              }
            }
            if (inside)
              neighbours.push_back(
                  static_cast<std::int32_t>((static_cast<std::int64_t>(c[2]) * cells[1] + c[1]) * cells[0] + c[0]));
          }
      std::sort(neighbours.begin(), neighbours.end());
      neighbours.erase(std::unique(neighbours.begin(), neighbours.end()), neighbours.end());
      partners.clear();
      for (std::int32_t c : neighbours)
        for (std::int32_t q = start[c]; q < start[c + 1]; ++q) {
          const std::int32_t j = order[q];
          if (j > i && within(m, x, i, j, reach)) partners.push_back(j);
        }
      std::sort(partners.begin(), partners.end());
      for (std::int32_t j : partners) mine.push_back({i, j});
    }
  };
  if (threads > 1) {
#pragma omp parallel num_threads(threads)
    search();
  } else {
    search();  // no runtime call at all on one thread
  }
  for (const auto& b : blocks) out.insert(out.end(), b.begin(), b.end());
}

bool VerletList::update(const Model& m, const std::vector<Vec3>& x, double skin) {
  bool fresh = skin != skin_ || x_built_.size() != x.size();
  if (!fresh) {
    const double limit = 0.25 * skin * skin;  // (skin/2)^2
    const std::size_t n = x.size();
    const auto moved = [&](std::size_t i) {
      const Vec3 d = separation(m, x_built_[i], x[i]);
      return dot(d, d) > limit;
    };
    if (m.threads <= 1 || n < 1024) {
      for (std::size_t i = 0; i < n && !fresh; ++i) fresh = moved(i);
    } else {
      int any = 0;
#pragma omp parallel for schedule(static) num_threads(m.threads) reduction(| : any)
      for (std::size_t i = 0; i < n; ++i) any |= moved(i);
      fresh = any != 0;
    }
  }
  if (!fresh) return false;
  cell_pairs(m, x, skin, pairs_);
  x_built_ = x;
  skin_ = skin;
  ++builds_;
  return true;
}

}  // namespace fracdem::neighbor
