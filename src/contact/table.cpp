// The contact slab (include/fracdem/contacts.hpp, contact/table.hpp): free slots kept as bits, a
// new contact placed near the contact visited before it, arrays grown with headroom so that a run
// in steady state does not allocate.
#include "contact/table.hpp"

#include <algorithm>
#include <bit>
#include <stdexcept>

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
  c_.pair_coefficients_ = false;
  c_.law_coef.clear();
  for (const auto& in : m.interactions) {
    c_.pair_coefficients_ = c_.pair_coefficients_ || in.coefficients_per_pair();
    c_.law_coef.insert(c_.law_coef.end(), in.fixed_coefficients(), in.fixed_coefficients() + 2);
  }
  if (c_.pair_coefficients_) core::grow(c_.pair_coef, 2 * c_.capacity(), 0.0);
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
  if (c_.pair_coefficients_) core::grow(c_.pair_coef, 2 * n, 0.0);
  core::grow(c_.free_bits_, (n + 63) / 64, std::uint64_t{0});
  for (std::size_t k = had; k < n; ++k) set_free(k, true);
}

void Table::set_free(std::size_t k, bool free) {
  const std::uint64_t bit = std::uint64_t{1} << (k & 63);
  c_.free_bits_[k >> 6] = free ? c_.free_bits_[k >> 6] | bit : c_.free_bits_[k >> 6] & ~bit;
}

std::int64_t Table::free_in(std::size_t lo, std::size_t hi, bool last) const {
  hi = std::min(hi, c_.capacity());
  if (lo >= hi) return -1;
  const std::size_t w0 = lo >> 6, w1 = (hi - 1) >> 6;
  // the free bits of word w within [lo, hi)
  const auto bits = [&](std::size_t w) {
    std::uint64_t b = c_.free_bits_[w];
    if (w == w0) b &= ~std::uint64_t{0} << (lo & 63);
    if (w == w1 && (hi & 63) != 0) b &= ~(~std::uint64_t{0} << (hi & 63));
    return b;
  };
  if (last) {
    for (std::size_t w = w1 + 1; w-- > w0;)
      if (const auto b = bits(w))
        return static_cast<std::int64_t>(w * 64 + 63 - static_cast<std::size_t>(std::countl_zero(b)));
  } else {
    for (std::size_t w = w0; w <= w1; ++w)
      if (const auto b = bits(w))
        return static_cast<std::int64_t>(w * 64 + static_cast<std::size_t>(std::countr_zero(b)));
  }
  return -1;
}

std::int32_t Table::any_free() {
  const std::size_t words = c_.free_bits_.size();
  for (std::size_t q = 0; q < words; ++q) {
    const std::size_t w = (c_.free_cursor_ + q) % words;
    if (const auto b = c_.free_bits_[w]) {
      c_.free_cursor_ = w;
      return static_cast<std::int32_t>(w * 64 + static_cast<std::size_t>(std::countr_zero(b)));
    }
  }
  throw std::logic_error("contact table: no free slot");
}

std::int32_t Table::allocate(std::int32_t a, std::int32_t b, std::int16_t law_index) {
  if (free_count() == 0) reserve(std::max<std::size_t>(64, c_.capacity() + c_.capacity() / 2));
  const std::int32_t k = any_free();
  set_free(static_cast<std::size_t>(k), false);
  init(k, a, b, law_index);
  ++c_.live_;
  return k;
}

void Table::take(std::vector<std::int32_t>& slots) {
  const std::size_t n = slots.size(), have = free_count();
  if (have < n) reserve(std::max<std::size_t>(64, c_.capacity() + std::max(n - have, c_.capacity() / 2)));
  for (auto& k : slots) {
    std::int64_t at = -1;
    if (k >= 0) {
      const auto h = static_cast<std::size_t>(k);
      at = free_in(h > kNear ? h - kNear : 0, h, true);
      if (at < 0) at = free_in(h + 1, h + 1 + kNear, false);
    }
    if (at < 0) at = any_free(), ++c_.displaced_;
    k = static_cast<std::int32_t>(at);
    set_free(static_cast<std::size_t>(at), false);
  }
  c_.live_ += n;
}

void Table::init(std::int32_t k, std::int32_t a, std::int32_t b, std::int16_t law_index) {
  c_.i[k] = a, c_.j[k] = b;
  c_.rec[k] = ContactRecord{};
  c_.rec[k].law = law_index;
  c_.rec[k].status = ContactStatus::Touching;
  c_.t_begin[k] = c_.t_end[k] = 0.0;
  std::fill_n(c_.state(k), c_.state_size, 0.0);
  if (c_.pair_coefficients_) c_.pair_coef[2 * k] = c_.pair_coef[2 * k + 1] = 0.0;
}

void Table::release(std::int32_t k) {
  detach_memory(k);
  c_.rec[k].status = ContactStatus::Free;
  set_free(static_cast<std::size_t>(k), true);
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
  // the whole permutation: the live slots in `order`, a free place after every kGapEvery while
  // the free slots last (they fill the free places in order), the rest after
  const std::size_t gaps = std::min(n / kGapEvery, cap - n);
  renamed.assign(cap, -1);
  from.assign(cap, -1);
  for (std::size_t q = 0; q < n; ++q) {
    const std::size_t at = q + std::min(q / kGapEvery, gaps);  // (the q-th live place)
    from[at] = order[q], renamed[order[q]] = static_cast<std::int32_t>(at);
  }
  for (std::size_t p = 0, old = 0; p < cap; ++p)
    if (from[p] < 0) {
      while (renamed[old] >= 0) ++old;
      from[p] = static_cast<std::int32_t>(old++);
    }
  const auto ss = static_cast<std::size_t>(c_.state_size);
  ContactRecord r_aside;
  std::int32_t i_aside = 0, j_aside = 0;
  double tb_aside = 0.0, te_aside = 0.0;
  double ls_aside[laws::kMaxStateSize], pc_aside[2];
  const std::size_t pc = c_.pair_coefficients_ ? 2 : 0;
  const auto move = [&](std::size_t to, std::size_t src) {  // index cap: the value set aside
    (to == cap ? r_aside : c_.rec[to]) = src == cap ? r_aside : c_.rec[src];
    (to == cap ? i_aside : c_.i[to]) = src == cap ? i_aside : c_.i[src];
    (to == cap ? j_aside : c_.j[to]) = src == cap ? j_aside : c_.j[src];
    (to == cap ? tb_aside : c_.t_begin[to]) = src == cap ? tb_aside : c_.t_begin[src];
    (to == cap ? te_aside : c_.t_end[to]) = src == cap ? te_aside : c_.t_end[src];
    for (std::size_t c = 0; c < ss; ++c)
      (to == cap ? ls_aside[c] : c_.law_state[to * ss + c]) = src == cap ? ls_aside[c] : c_.law_state[src * ss + c];
    for (std::size_t c = 0; c < pc; ++c)
      (to == cap ? pc_aside[c] : c_.pair_coef[to * 2 + c]) = src == cap ? pc_aside[c] : c_.pair_coef[src * 2 + c];
  };
  // (the records, 48 bytes at random: three quarters of the renumbering's time waited for them)
  core::permute(from, done, cap, move, [&](std::size_t src) {
    __builtin_prefetch(&c_.rec[src], 1);
    __builtin_prefetch(&c_.t_begin[src], 1);
  });
  // every place free but the live ones' (none beyond the capacity)
  std::fill(c_.free_bits_.begin(), c_.free_bits_.end(), ~std::uint64_t{0});
  if (cap % 64 != 0) c_.free_bits_.back() = ~(~std::uint64_t{0} << (cap % 64));
  for (const auto k : order) set_free(static_cast<std::size_t>(renamed[k]), false);
  c_.free_cursor_ = 0;
  c_.live_ = n;
  c_.displaced_ = 0;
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
