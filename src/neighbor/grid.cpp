#include "neighbor/grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fracdem::neighbor {

int Grid::coord(const Vec3& p, int k) const {
  if (k >= box_->dim) return 0;
  int c = static_cast<int>(std::floor((p[k] - lo_[k]) / size_[k]));
  if (box_->periodic[k]) c = ((c % n_[k]) + n_[k]) % n_[k];
  return std::clamp(c, 0, n_[k] - 1);
}

void Grid::build(const Box& box, const std::vector<Vec3>& x, double width) {
  box_ = &box;
  const std::size_t n = x.size();
  // the domain on periodic axes, the particles' bounding box on the others
  double span[3] = {0, 0, 0};
  for (int k = 0; k < 3; ++k) {
    n_[k] = 1, size_[k] = 1.0, lo_[k] = 0.0;
    if (k >= box.dim) continue;
    if (box.periodic[k]) {
      lo_[k] = box.lower[k], span[k] = box.len[k];
    } else if (n > 0) {
      double a = std::numeric_limits<double>::infinity(), b = -a;
      for (const auto& p : x) a = std::min(a, p[k]), b = std::max(b, p[k]);
      lo_[k] = a, span[k] = b - a;
    }
  }
  // cells at least `width` wide, and no more cells in all than ~4 per particle (sparse systems)
  const double max_cells = 4.0 * static_cast<double>(n) + 64.0;
  // no width (no particles yet to size cells by: a run that only inserts): one cell per axis
  const double first = width > 0.0 ? width : std::numeric_limits<double>::max();
  for (double w = first;; w *= 1.25) {
    double total = 1.0;
    for (int k = 0; k < box.dim; ++k) {
      const double len = std::max(span[k], w);
      int c = static_cast<int>(std::min(std::floor(len / w), max_cells));
      c = std::max(c, 1);
      // a periodic axis needs three cells for a stencil without repeats; fewer: one cell
      if (box.periodic[k] && c < 3) c = 1;
      n_[k] = c, size_[k] = len / c;
      total *= c;
    }
    if (total <= max_cells) break;
  }
  // Lees-Edwards: with one cell along gradient the images through its faces sit anywhere along
  // flow, so one cell there too
  if (box.sheared() && n_[box.gradient] == 1) n_[box.flow] = 1, size_[box.flow] = span[box.flow];
  // counting sort into cells (CSR)
  const std::int64_t nc = cells();
  start_.assign(static_cast<std::size_t>(nc + 1), 0);
  cell_of_.resize(n);
  order_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const int cx = coord(x[i], 0), cy = coord(x[i], 1), cz = coord(x[i], 2);
    cell_of_[i] = static_cast<std::int32_t>((static_cast<std::int64_t>(cz) * n_[1] + cy) * n_[0] + cx);
    ++start_[cell_of_[i] + 1];
  }
  for (std::int64_t c = 0; c < nc; ++c) start_[c + 1] += start_[c];
  fill_.assign(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) order_[fill_[cell_of_[i]]++] = static_cast<std::int32_t>(i);
}

int Grid::stencil(const int c0[3], std::int32_t out[27], const Vec3& p) const {
  int count = 0;
  const int g = box_->gradient, f = box_->flow;
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int d[3] = {dx, dy, dz};
        int c[3], base[3] = {c0[0], c0[1], c0[2]};
        // Lees-Edwards: the cells beyond a gradient face are those of the image there, whose flow
        // coordinates are displaced by the offset (up: +offset, so partners near p - offset)
        if (g >= 0 && n_[g] > 1 && (c0[g] + d[g] < 0 || c0[g] + d[g] >= n_[g])) {
          Vec3 q = p;
          q[f] -= (c0[g] + d[g] < 0 ? -1.0 : 1.0) * box_->offset;
          base[f] = coord(q, f);
        }
        bool inside = true;
        for (int k = 0; k < 3 && inside; ++k) {
          c[k] = base[k] + d[k];
          if (k >= box_->dim || n_[k] == 1) {
            inside = d[k] == 0;
            c[k] = 0;
          } else if (box_->periodic[k]) {
            c[k] = (c[k] + n_[k]) % n_[k];  // three cells or more: no repeats
          } else if (c[k] < 0 || c[k] >= n_[k]) {
            inside = false;
          }
        }
        if (inside)
          out[count++] = static_cast<std::int32_t>((static_cast<std::int64_t>(c[2]) * n_[1] + c[1]) * n_[0] + c[0]);
      }
  return count;
}

}  // namespace fracdem::neighbor
