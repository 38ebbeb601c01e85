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
  i.resize(n, 0), j.resize(n, 0), status.resize(n, ContactStatus::Free), law.resize(n, 0);
  coef.resize(n, {0.0, 0.0});
  for (int p = 0; p < 2; ++p) overlap_[p].resize(n, 0.0), force_[p].resize(n, 0.0);
  t_begin.resize(n, 0.0), t_end.resize(n, 0.0), max_overlap.resize(n, 0.0);
  law_state.resize(n * static_cast<std::size_t>(state_size), 0.0);
  history.resize(n, -1);
  // new slots are taken lowest first
  free_slots.reserve(n);
  for (std::size_t k = n; k-- > old;) free_slots.push_back(static_cast<std::int32_t>(k));
}

std::int32_t Contacts::allocate(std::int32_t a, std::int32_t b, std::int16_t law_index) {
  if (free_slots.empty()) reserve(std::max<std::size_t>(64, capacity() + capacity() / 2));
  const std::int32_t k = free_slots.back();
  free_slots.pop_back();
  i[k] = a, j[k] = b, law[k] = law_index;
  status[k] = ContactStatus::Touching;
  coef[k] = {0.0, 0.0};
  for (int p = 0; p < 2; ++p) overlap_[p][k] = 0.0, force_[p][k] = 0.0;
  t_begin[k] = t_end[k] = max_overlap[k] = 0.0;
  std::fill_n(state(k), state_size, 0.0);
  history[k] = -1;
  ++live;
  return k;
}

void Contacts::release(std::int32_t k) {
  if (history[k] >= 0) free_histories.push_back(history[k]);
  history[k] = -1;
  status[k] = ContactStatus::Free;
  free_slots.push_back(k);
  --live;
}

fractional::History& Contacts::attach_history(std::int32_t k) {
  if (free_histories.empty()) {
    histories.emplace_back();
    history[k] = static_cast<std::int32_t>(histories.size()) - 1;
  } else {
    history[k] = free_histories.back();  // its vectors keep their capacity: no allocation
    free_histories.pop_back();
  }
  return histories[history[k]];
}

void Contacts::clear() {
  for (std::size_t k = 0; k < capacity(); ++k)
    if (is_live(k)) release(static_cast<std::int32_t>(k));
}

}  // namespace fracdem
