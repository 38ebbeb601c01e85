// The contact slab (include/fracdem/contacts.hpp): slots reused through a free stack, arrays grown
// with headroom so that a run in steady state does not allocate.
#include <algorithm>

#include "fracdem/contacts.hpp"

namespace fracdem {

std::vector<std::int32_t> Contacts::ordered() const {
  std::vector<std::int32_t> out;
  out.reserve(live);
  for (std::size_t k = 0; k < capacity(); ++k)
    if (is_live(k)) out.push_back(static_cast<std::int32_t>(k));
  std::sort(out.begin(), out.end(),
            [&](std::int32_t a, std::int32_t b) { return i[a] != i[b] ? i[a] < i[b] : j[a] < j[b]; });
  return out;
}

std::int32_t Contacts::find(std::int32_t a, std::int32_t b) const {
  for (std::size_t k = 0; k < capacity(); ++k)
    if (is_live(k) && ((i[k] == a && j[k] == b) || (b >= 0 && i[k] == b && j[k] == a)))
      return static_cast<std::int32_t>(k);
  return -1;
}

void Contacts::reserve(std::size_t n) {
  const std::size_t old = capacity();
  if (n <= old) return;
  rec.resize(n);
  i.resize(n, 0), j.resize(n, 0);
  t_begin.resize(n, 0.0), t_end.resize(n, 0.0);
  law_state.resize(n * static_cast<std::size_t>(state_size), 0.0);
  // new slots are taken lowest first
  free_slots.reserve(n);
  for (std::size_t k = n; k-- > old;) free_slots.push_back(static_cast<std::int32_t>(k));
}

std::int32_t Contacts::allocate(std::int32_t a, std::int32_t b, std::int16_t law_index) {
  if (free_slots.empty()) reserve(std::max<std::size_t>(64, capacity() + capacity() / 2));
  const std::int32_t k = free_slots.back();
  free_slots.pop_back();
  init(k, a, b, law_index);
  ++live;
  return k;
}

void Contacts::take(std::size_t n, std::vector<std::int32_t>& slots) {
  if (free_slots.size() < n) reserve(std::max<std::size_t>(64, capacity() + std::max(n, capacity() / 2)));
  slots.resize(n);
  for (std::size_t q = 0; q < n; ++q) slots[q] = free_slots[free_slots.size() - 1 - q];
  free_slots.resize(free_slots.size() - n);
  live += n;
}

void Contacts::init(std::int32_t k, std::int32_t a, std::int32_t b, std::int16_t law_index) {
  i[k] = a, j[k] = b;
  rec[k] = ContactRecord{};
  rec[k].law = law_index;
  rec[k].status = ContactStatus::Touching;
  t_begin[k] = t_end[k] = 0.0;
  std::fill_n(state(k), state_size, 0.0);
}

void Contacts::release(std::int32_t k) {
  if (rec[k].history >= 0) free_histories.push_back(rec[k].history);
  if (rec[k].history <= -2) free_young.push_back(-2 - rec[k].history);
  rec[k].history = -1;
  rec[k].status = ContactStatus::Free;
  free_slots.push_back(k);
  --live;
}

fractional::History& Contacts::attach_history(std::int32_t k) {
  if (free_histories.empty()) {
    histories.emplace_back();
    rec[k].history = static_cast<std::int32_t>(histories.size()) - 1;
  } else {
    rec[k].history = free_histories.back();  // its vectors keep their capacity: no allocation
    free_histories.pop_back();
  }
  return histories[rec[k].history];
}

double* Contacts::attach_young(std::int32_t k) {
  std::int32_t q;
  if (free_young.empty()) {
    q = static_cast<std::int32_t>(young.size() / young_stride);
    young.resize(young.size() + young_stride);  // grows with headroom (a vector): rare in steady state
  } else {
    q = free_young.back();
    free_young.pop_back();
  }
  rec[k].history = -2 - q;
  return young_of(static_cast<std::size_t>(k));
}

void Contacts::compact(const std::vector<std::int32_t>& order, std::vector<std::int32_t>& renamed, Contacts& spare,
                       int threads) {
  const std::size_t cap = capacity(), n = order.size();
  const auto ss = static_cast<std::size_t>(state_size);
  renamed.assign(cap, -1);
  // into the spare's arrays (kept between calls: no allocation once they are large enough), then swap
  spare.rec.assign(cap, ContactRecord{});
  spare.i.assign(cap, 0), spare.j.assign(cap, 0), spare.t_begin.assign(cap, 0.0), spare.t_end.assign(cap, 0.0);
  spare.law_state.assign(law_state.size(), 0.0);
#pragma omp parallel for schedule(static) num_threads(threads) if (threads > 1 && n > 4096)
  for (std::size_t q = 0; q < n; ++q) {
    const auto k = static_cast<std::size_t>(order[q]);
    renamed[k] = static_cast<std::int32_t>(q);
    spare.rec[q] = rec[k], spare.i[q] = i[k], spare.j[q] = j[k];
    spare.t_begin[q] = t_begin[k], spare.t_end[q] = t_end[k];
    std::copy_n(law_state.begin() + static_cast<std::ptrdiff_t>(k * ss), ss,
                spare.law_state.begin() + static_cast<std::ptrdiff_t>(q * ss));
  }
  rec.swap(spare.rec), i.swap(spare.i), j.swap(spare.j), t_begin.swap(spare.t_begin), t_end.swap(spare.t_end);
  law_state.swap(spare.law_state);
  free_slots.clear();
  for (std::size_t k = cap; k-- > n;) free_slots.push_back(static_cast<std::int32_t>(k));
  live = n;
}

}  // namespace fracdem
