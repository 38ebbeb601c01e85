// The contact slab (include/fracdem/contacts.hpp, contact/table.hpp): slots reused through a free
// stack, arrays grown with headroom so that a run in steady state does not allocate.
#include "contact/table.hpp"

#include <algorithm>

#include "core/capacity.hpp"
#include "core/permute.hpp"
#include "fractional/caputo.hpp"
#include "laws/list.hpp"

namespace fracdem {

std::vector<std::int32_t> Contacts::ordered() const {
  std::vector<std::int32_t> out;
  out.reserve(live_);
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

}  // namespace fracdem

namespace fracdem::contact {

void Table::lay_out(const Model& m) {
  c_.state_size = m.contact_state_size;
  for (const auto& in : m.interactions)
    if (in.caputo) {
      const auto n = static_cast<std::size_t>(in.components);  // (the vector overlap's, side by side)
      c_.young_stride_ = std::max(c_.young_stride_, n * in.caputo->young_stride());
      c_.old_stride_ = std::max(c_.old_stride_, n * in.caputo->old_states());
      c_.old_head_stride_ = std::max(c_.old_head_stride_, n * fractional::Caputo::kOldHead);
      c_.history_group_ = std::max(c_.history_group_, n);
    }
}

void Table::reserve(std::size_t n) {
  const std::size_t had = c_.capacity();
  if (n <= had) return;
  core::grow(c_.rec, n);
  core::grow(c_.i, n, 0), core::grow(c_.j, n, 0);
  core::grow(c_.t_begin, n, 0.0), core::grow(c_.t_end, n, 0.0);
  core::grow(c_.law_state, n * static_cast<std::size_t>(c_.state_size), 0.0);
  // new slots are taken lowest first
  c_.free_slots_.reserve(n);
  for (std::size_t k = n; k-- > had;) c_.free_slots_.push_back(static_cast<std::int32_t>(k));
}

std::int32_t Table::allocate(std::int32_t a, std::int32_t b, std::int16_t law_index) {
  if (c_.free_slots_.empty()) reserve(std::max<std::size_t>(64, c_.capacity() + c_.capacity() / 2));
  const std::int32_t k = c_.free_slots_.back();
  c_.free_slots_.pop_back();
  init(k, a, b, law_index);
  ++c_.live_;
  return k;
}

void Table::take(std::size_t n, std::vector<std::int32_t>& slots) {
  if (c_.free_slots_.size() < n) reserve(std::max<std::size_t>(64, c_.capacity() + std::max(n, c_.capacity() / 2)));
  slots.resize(n);
  for (std::size_t q = 0; q < n; ++q) slots[q] = c_.free_slots_[c_.free_slots_.size() - 1 - q];
  c_.free_slots_.resize(c_.free_slots_.size() - n);
  c_.live_ += n;
}

void Table::init(std::int32_t k, std::int32_t a, std::int32_t b, std::int16_t law_index) {
  c_.i[k] = a, c_.j[k] = b;
  c_.rec[k] = ContactRecord{};
  c_.rec[k].law = law_index;
  c_.rec[k].status = ContactStatus::Touching;
  c_.t_begin[k] = c_.t_end[k] = 0.0;
  std::fill_n(c_.state(k), c_.state_size, 0.0);
}

void Table::release(std::int32_t k) {
  detach_memory(k);
  c_.rec[k].status = ContactStatus::Free;
  c_.free_slots_.push_back(k);
  --c_.live_;
}

void Table::detach_memory(std::int32_t k) {
  const auto q = static_cast<std::int32_t>(c_.memory_slot(k));
  switch (c_.memory_kind(k)) {
    case Memory::None:
      break;
    case Memory::General:
      c_.free_histories_.push_back(q);
      break;
    case Memory::Young:
      c_.free_young_.push_back(q);
      break;
    case Memory::Old:
      c_.free_old_.push_back(q);
      break;
  }
  c_.rec[k].memory = 0;
}

namespace {
std::int32_t tag(std::int32_t slot, Memory kind) { return slot * 4 + static_cast<std::int32_t>(kind); }

// a free slot of a pool of stride doubles (the pool grows with headroom, a vector: rare in
// steady state)
std::int32_t take_slot(std::vector<double>& pool, std::size_t stride, std::vector<std::int32_t>& free) {
  if (free.empty()) {
    const auto q = static_cast<std::int32_t>(pool.size() / stride);
    pool.resize(pool.size() + stride);
    return q;
  }
  const std::int32_t q = free.back();
  free.pop_back();
  return q;
}
}  // namespace

fractional::History& Table::attach_history(std::int32_t k) {
  std::int32_t q;
  if (c_.free_histories_.empty()) {
    q = static_cast<std::int32_t>(c_.histories_.size() / c_.history_group_);
    c_.histories_.resize(c_.histories_.size() + c_.history_group_);
  } else {
    q = c_.free_histories_.back();  // its vectors keep their capacity: no allocation
    c_.free_histories_.pop_back();
  }
  c_.rec[k].memory = tag(q, Memory::General);
  return c_.history_of(static_cast<std::size_t>(k));
}

double* Table::attach_young(std::int32_t k) {
  c_.rec[k].memory = tag(take_slot(c_.young_, c_.young_stride_, c_.free_young_), Memory::Young);
  return c_.young_of(static_cast<std::size_t>(k));
}

double* Table::exchange_history_for_old(std::int32_t k) {
  const auto slot = static_cast<std::int32_t>(c_.memory_slot(static_cast<std::size_t>(k)));
  double* o = attach_old(k);
  c_.free_histories_.push_back(slot);
  return o;
}

double* Table::attach_old(std::int32_t k) {
  // (the heads count the slots: a kernel without exponentials, a = 0, has states of none)
  const std::int32_t q = take_slot(c_.old_heads_, c_.old_head_stride_, c_.free_old_);
  const std::size_t slots = c_.old_heads_.size() / c_.old_head_stride_;
  if (c_.old_.size() < slots * c_.old_stride_) c_.old_.resize(slots * c_.old_stride_);
  c_.rec[k].memory = tag(q, Memory::Old);
  return c_.old_of(static_cast<std::size_t>(k));
}

void Table::compact(const std::vector<std::int32_t>& order, std::vector<std::int32_t>& renamed,
                    CompactScratch& scratch) {
  auto& from = scratch.from;
  auto& done = scratch.done;
  const std::size_t cap = c_.capacity(), n = order.size();
  // the whole permutation: the live slots in `order`, then the free ones as they were
  renamed.assign(cap, -1);
  from.resize(cap);
  for (std::size_t q = 0; q < n; ++q) from[q] = order[q], renamed[order[q]] = static_cast<std::int32_t>(q);
  std::size_t q = n;
  for (std::size_t k = 0; k < cap; ++k)
    if (renamed[k] < 0) from[q++] = static_cast<std::int32_t>(k);
  const auto ss = static_cast<std::size_t>(c_.state_size);
  ContactRecord r_aside;
  std::int32_t i_aside = 0, j_aside = 0;
  double tb_aside = 0.0, te_aside = 0.0;
  double ls_aside[laws::kMaxStateSize];
  core::permute(from, done, cap, [&](std::size_t to, std::size_t src) {  // index cap: the value set aside
    (to == cap ? r_aside : c_.rec[to]) = src == cap ? r_aside : c_.rec[src];
    (to == cap ? i_aside : c_.i[to]) = src == cap ? i_aside : c_.i[src];
    (to == cap ? j_aside : c_.j[to]) = src == cap ? j_aside : c_.j[src];
    (to == cap ? tb_aside : c_.t_begin[to]) = src == cap ? tb_aside : c_.t_begin[src];
    (to == cap ? te_aside : c_.t_end[to]) = src == cap ? te_aside : c_.t_end[src];
    for (std::size_t c = 0; c < ss; ++c)
      (to == cap ? ls_aside[c] : c_.law_state[to * ss + c]) = src == cap ? ls_aside[c] : c_.law_state[src * ss + c];
  });
  c_.free_slots_.clear();
  for (std::size_t k = cap; k-- > n;) c_.free_slots_.push_back(static_cast<std::int32_t>(k));
  c_.live_ = n;
  // the history pools in the same order, so that the passes stream through them too
  compact_pool(Memory::Young, {{&c_.young_, c_.young_stride_}}, c_.free_young_, scratch);
  compact_pool(Memory::Old, {{&c_.old_heads_, c_.old_head_stride_}, {&c_.old_, c_.old_stride_}}, c_.free_old_, scratch);
}

void Table::compact_pool(Memory kind, std::initializer_list<Pool> pools, std::vector<std::int32_t>& free,
                         CompactScratch& scratch) {
  auto& from = scratch.from;
  auto& done = scratch.done;
  auto& aside = scratch.aside;
  const Pool& first = *pools.begin();
  if (first.stride == 0 || first.data->empty()) return;
  const std::size_t slots = first.data->size() / first.stride;
  // the used slots in contact order, then the free ones as they were
  from.resize(slots);
  done.assign(slots, 0);
  std::size_t n = 0;
  for (std::size_t k = 0; k < c_.capacity(); ++k)
    if (c_.is_live(k) && c_.memory_kind(k) == kind) {
      const std::size_t q = c_.memory_slot(k);
      from[n] = static_cast<std::int32_t>(q), done[q] = 1;
      c_.rec[k].memory = static_cast<std::int32_t>(n * 4 + static_cast<std::size_t>(kind));
      ++n;
    }
  for (std::size_t q = 0, at = n; q < slots; ++q)
    if (!done[q]) from[at++] = static_cast<std::int32_t>(q);
  for (const Pool& pool : pools) {
    const std::size_t stride = pool.stride;
    if (stride == 0) continue;
    double* d = pool.data->data();
    aside.resize(stride);
    core::permute(from, done, slots, [&](std::size_t to, std::size_t src) {
      const double* a = src == slots ? aside.data() : d + src * stride;
      std::copy_n(a, stride, to == slots ? aside.data() : d + to * stride);
    });
  }
  free.clear();
  for (std::size_t q = slots; q-- > n;) free.push_back(static_cast<std::int32_t>(q));
}

}  // namespace fracdem::contact
