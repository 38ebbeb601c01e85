// The contact slab (include/fracdem/contacts.hpp): slots reused through a free stack, arrays grown
// with headroom so that a run in steady state does not allocate.
#include <algorithm>

#include "fracdem/contacts.hpp"
#include "fracdem/laws.hpp"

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

void Contacts::compact(const std::vector<std::int32_t>& order, std::vector<std::int32_t>& renamed,
                       std::vector<std::int32_t>& from, std::vector<std::uint8_t>& done) {
  const std::size_t cap = capacity(), n = order.size();
  // the whole permutation: the live slots in `order`, then the free ones as they were
  renamed.assign(cap, -1);
  from.resize(cap);
  for (std::size_t q = 0; q < n; ++q) from[q] = order[q], renamed[order[q]] = static_cast<std::int32_t>(q);
  std::size_t q = n;
  for (std::size_t k = 0; k < cap; ++k)
    if (renamed[k] < 0) from[q++] = static_cast<std::int32_t>(k);
  // every array in place, cycle by cycle: slot q takes what was at from[q]
  const auto permute = [&](auto&& move) {
    done.assign(cap, 0);
    for (std::size_t s0 = 0; s0 < cap; ++s0) {
      if (done[s0] || static_cast<std::size_t>(from[s0]) == s0) continue;
      move(cap, s0);  // s0's value aside
      std::size_t at = s0;
      for (;;) {
        done[at] = 1;
        const auto src = static_cast<std::size_t>(from[at]);
        if (src == s0) {
          move(at, cap);  // the value set aside
          break;
        }
        move(at, src);
        at = src;
      }
    }
  };
  const auto ss = static_cast<std::size_t>(state_size);
  ContactRecord r_aside;
  std::int32_t i_aside = 0, j_aside = 0;
  double tb_aside = 0.0, te_aside = 0.0;
  double ls_aside[laws::kMaxStateSize];
  permute([&](std::size_t to, std::size_t src) {  // index cap: the value set aside
    (to == cap ? r_aside : rec[to]) = src == cap ? r_aside : rec[src];
    (to == cap ? i_aside : i[to]) = src == cap ? i_aside : i[src];
    (to == cap ? j_aside : j[to]) = src == cap ? j_aside : j[src];
    (to == cap ? tb_aside : t_begin[to]) = src == cap ? tb_aside : t_begin[src];
    (to == cap ? te_aside : t_end[to]) = src == cap ? te_aside : t_end[src];
    for (std::size_t c = 0; c < ss; ++c)
      (to == cap ? ls_aside[c] : law_state[to * ss + c]) = src == cap ? ls_aside[c] : law_state[src * ss + c];
  });
  free_slots.clear();
  for (std::size_t k = cap; k-- > n;) free_slots.push_back(static_cast<std::int32_t>(k));
  live = n;
}

}  // namespace fracdem
