#include "neighbor/list.hpp"

#include <algorithm>
#include <atomic>
#include <cassert>
#include <stdexcept>

#include "core/parallel.hpp"

namespace fracdem::neighbor {

void List::build(const Box& box, const std::vector<Vec3>& x, const std::vector<double>& radius, double skin_,
                 int threads, const std::vector<std::int64_t>& id, std::size_t owned) {
  id_ = id;
  const std::size_t n = x.size();
  double rmax = 0.0;
  for (double r : radius) rmax = std::max(rmax, r);
  // binned where they are in the box: under Lees-Edwards shear a position a step beyond a
  // gradient face is its image's, displaced along flow
  if (box.sheared()) {
    wrapped_.resize(n);
    for (std::size_t i = 0; i < n; ++i) wrapped_[i] = box.wrap(x[i]);
  }
  const std::vector<Vec3>& xb = box.sheared() ? wrapped_ : x;
  grid_.build(box, xb, 2.0 * rmax + skin_);
  const auto& order = grid_.order();
  // each row twice: count, then fill and sort (no scratch beyond the list itself)
  const auto scan = [&](std::size_t i, auto&& take) {
    const int c0[3] = {grid_.coord(xb[i], 0), grid_.coord(xb[i], 1), grid_.coord(xb[i], 2)};
    std::int32_t cells[27];
    const int nc = grid_.stencil(c0, cells, xb[i]);
    const auto ii = static_cast<std::int32_t>(i);
    const bool ghost = i >= owned;
    for (int c = 0; c < nc; ++c)
      for (std::int32_t q = grid_.start(cells[c]); q < grid_.start(cells[c] + 1); ++q) {
        const std::int32_t j = order[q];
        if (j == ii || (ghost && static_cast<std::size_t>(j) >= owned)) continue;
        const Vec3 d = box.separation(x[i], x[j]);
        const double r = radius[i] + radius[j] + skin_;
        if (dot(d, d) < r * r) take(j);
      }
  };
  upper_.resize(n);  // (the rows' counts first, in the array their upper bounds then take)
  core::parallel_for(n, threads, [&](std::size_t i) {
    std::int32_t k = 0;
    scan(i, [&](std::int32_t) { ++k; });
    upper_[i] = k;
  });
  start_.resize(n + 1);
  start_[0] = 0;
  for (std::size_t i = 0; i < n; ++i) start_[i + 1] = start_[i] + upper_[i];
  const std::size_t total = static_cast<std::size_t>(start_[n]);
  if (partner.capacity() < total) partner.reserve(total + total / 5);  // headroom: rebuilds rarely allocate
  if (contact_.capacity() < total) contact_.reserve(total + total / 5);
  partner.resize(total);
  contact_.assign(total, -1);
  lower_.assign(n, 0);
  core::parallel_for(n, threads, [&](std::size_t i) {
    std::int32_t* row = partner.data() + start_[i];
    std::int32_t k = 0;
    scan(i, [&](std::int32_t j) { row[k++] = j; });
    const auto by_key = [&](std::int32_t a, std::int32_t b) { return key(a) < key(b); };
    std::sort(row, row + k, by_key);
    upper_[i] = static_cast<std::int32_t>(std::upper_bound(row, row + k, static_cast<std::int32_t>(i), by_key) -
                                          partner.data());
  });
  x_ref = x;
  built_at = box.time;
  skin = skin_;
  ++builds;
  valid = true;
}

std::int32_t List::slot(std::int32_t i, std::int32_t j) const {
  const auto* b = partner.data() + start_[i];
  const auto* e = partner.data() + start_[i + 1];
  const auto* p = std::lower_bound(b, e, j, [&](std::int32_t a, std::int32_t q) { return key(a) < key(q); });
  return p != e && *p == j ? static_cast<std::int32_t>(p - partner.data()) : -1;
}

void List::attach(const Contacts& c) {
  std::fill(contact_.begin(), contact_.end(), -1);
  std::fill(lower_.begin(), lower_.end(), 0);
  for (std::size_t k = 0; k < c.capacity(); ++k) {
    if (!c.is_live(k) || c.j[k] < 0) continue;
    const std::int32_t a = slot(c.i[k], c.j[k]), b = slot(c.j[k], c.i[k]);
    if (a < 0 || b < 0) throw std::logic_error("neighbour list: a contact's pair is not listed");
    set(static_cast<std::size_t>(c.i[k]), a, static_cast<std::int32_t>(k));
    set(static_cast<std::size_t>(c.j[k]), b, static_cast<std::int32_t>(k));
  }
}

void List::set(std::size_t i, std::int32_t s, std::int32_t k) {
  assert(start_[i] <= s && s < start_[i + 1]);  // (a slot of another row would skew both rows' counts)
  std::int32_t& slot_k = contact_[static_cast<std::size_t>(s)];
  if (s < upper_[i] && (slot_k >= 0) != (k >= 0))  // (atomic: another pair of row i may change at once)
    std::atomic_ref<std::int32_t>(lower_[i]).fetch_add(k >= 0 ? 1 : -1, std::memory_order_relaxed);
  slot_k = k;
}

void List::point(std::int32_t i, std::int32_t j, std::int32_t k, std::int32_t at) {
  if (const std::int32_t a = at >= 0 ? at : slot(i, j); a >= 0) set(static_cast<std::size_t>(i), a, k);
  if (const std::int32_t b = slot(j, i); b >= 0) set(static_cast<std::size_t>(j), b, k);
}

void List::rename(const std::vector<std::int32_t>& renamed, int threads) {
  core::parallel_for(contact_.size(), threads, [&](std::size_t s) {
    if (const auto k = contact_[s]; k >= 0) contact_[s] = renamed[static_cast<std::size_t>(k)];
  });
}

}  // namespace fracdem::neighbor
