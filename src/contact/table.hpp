#pragma once
// The engine's side of the contact table (include/fracdem/contacts.hpp): slots taken from and
// given back to a free stack, the fractional memory attached and detached, the live slots
// renumbered. Arrays grow with headroom and never shrink, so a run in steady state does not
// allocate.
#include <cstdint>
#include <initializer_list>
#include <vector>

#include "fracdem/contacts.hpp"
#include "fracdem/model.hpp"

namespace fracdem::contact {

/// What compact() works in, kept by the caller so that repeated calls do not allocate: each
/// slot's source, the slots already moved, a history slot set aside while its cycle is followed.
struct CompactScratch {
  std::vector<std::int32_t> from;
  std::vector<std::uint8_t> done;
  std::vector<double> aside;
};

class Table {
 public:
  explicit Table(Contacts& c) : c_(c) {}

  /// An empty table laid out for the model: its law state per contact, and the size of a young
  /// and an old slot of the fractional memory (the largest any interaction's operator needs).
  void lay_out(const Model& m);
  std::size_t young_stride() const { return c_.young_stride_; }
  /// Whether no contact has had a history yet (the pools are empty).
  bool no_memory() const { return c_.histories_.empty() && c_.young_.empty() && c_.old_heads_.empty(); }

  /// Capacity for n slots at least (never shrinks).
  void reserve(std::size_t n);
  /// A free slot (reused, or the slab grows with headroom) holding a fresh Touching contact.
  std::int32_t allocate(std::int32_t a, std::int32_t b, std::int16_t law_index);
  /// Free slots for new contacts, for them to be set up with init() (several threads can then set
  /// up one each). On entry each of `slots` is a hint: the slot of the contact the passes visit
  /// just before the new one, or -1. Each takes the last free slot within kNear before its hint
  /// (where the passes have just read), else the first one within kNear after it, else any (it is
  /// then displaced: see displaced()), in the order given; the slab grows first when fewer slots
  /// are free than asked for. Contacts thus stay near the order the passes visit them in between
  /// renumberings.
  void take(std::vector<std::int32_t>& slots);
  static constexpr std::size_t kNear = 64;
  /// Make slot k (taken) a fresh Touching contact between a and b.
  void init(std::int32_t k, std::int32_t a, std::int32_t b, std::int16_t law_index);
  /// Free slot k (and its history).
  void release(std::int32_t k);

  /// Give contact k a History, reused when one is free (with its vectors' capacity).
  fractional::History& attach_history(std::int32_t k);
  /// Give contact k a young or an old slot (the pool grows when none is free); its address.
  double* attach_young(std::int32_t k);
  double* attach_old(std::int32_t k);
  /// Give contact k an old slot in place of its History, which goes back to the free ones (its
  /// vectors' capacity kept); the old slot's address.
  double* exchange_history_for_old(std::int32_t k);
  /// Free contact k's history, slot or History (the contact stays).
  void detach_memory(std::int32_t k);

  /// Renumber the live slots: order[n] (a list of every live slot) becomes the n-th live slot,
  /// with a free slot after every kGapEvery of them while the free slots last (room for the
  /// contacts that begin later in their place), the other free slots after the last; returns in
  /// `renamed` the new slot of each old one (-1 if free). Contacts in the order the step visits
  /// them make its passes stream through memory; the young and old slots follow (in contact
  /// order). In place, cycle by cycle.
  void compact(const std::vector<std::int32_t>& order, std::vector<std::int32_t>& renamed, CompactScratch& scratch);
  static constexpr std::size_t kGapEvery = 16;
  /// Contacts given a slot away from their place (take) since the last compact.
  std::size_t displaced() const { return c_.displaced_; }

 private:
  struct Pool {
    std::vector<double>* data;
    std::size_t stride;
  };
  void set_free(std::size_t k, bool free);
  std::size_t free_count() const { return c_.capacity() - c_.live_; }
  // the first free slot in [lo, hi) (last: the last one), or -1
  std::int64_t free_in(std::size_t lo, std::size_t hi, bool last) const;
  // a free slot anywhere, from the cursor on (there is one)
  std::int32_t any_free();
  // one pool's slots (a young pool, or an old slot's states and heads, in step) in contact order
  void compact_pool(Memory kind, std::initializer_list<Pool> pools, std::vector<std::int32_t>& free,
                    CompactScratch& scratch);
  Contacts& c_;
};

}  // namespace fracdem::contact
