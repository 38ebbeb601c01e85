#pragma once
// The contacts alive now: plain data owned by the State (structure of arrays over the slots of a
// slab), maintained by the engine (src/contact/). A slot is live while its status is not Free;
// freed slots are reused, so slot numbers carry no meaning: the engine's results never depend on
// them (checkpoints list contacts by particle pair).
//
// The per-step values (overlap, force) are kept twice: [parity] for the last committed step and
// [1 - parity] for the step in progress. A step writes the new values beside the old and commits
// by flipping the parity, so a step that fails leaves the committed ones as they were. What every
// step touches is one 48-byte record per contact; what only events touch is kept apart, and so are
// the law's coefficients where they depend on the pair (pair_coef).
#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include "fracdem/history.hpp"

namespace fracdem {

enum class ContactStatus : std::uint8_t {
  Touching = 0,  // the law acts
  Overlap = 1,   // released: the overlap returned to zero; a re-touch before the pair separates
                 // by the event tolerance continues this contact (no chatter)
  Tension = 2,   // released by the no-tension rule (P reached zero while overlapping)
  Free = 255,    // not a contact
};

/// Where a fractional contact's history lives: nowhere (another law), a History, or a slot of
/// the young or the old pool (fractional::Caputo's young and old slots, contiguous doubles).
enum class Memory : std::uint8_t { None = 0, General = 1, Young = 2, Old = 3 };

/// What a step reads and writes of every contact.
struct ContactRecord {
  double overlap[2] = {0.0, 0.0};  // m, at [parity] the last committed step's, at [1 - parity] the next
  double force[2] = {0.0, 0.0};    // P, N, likewise
  double max_overlap = 0.0;        // largest committed overlap before the last step, m
  std::int32_t memory = 0;         // fractional laws: where the history lives, Memory in the low two
                                   // bits, the slot in its pool above (Contacts::memory_kind/slot)
  std::int16_t law = 0;            // index into Model::interactions
  ContactStatus status = ContactStatus::Free;
  std::uint8_t no_tension = 0;  // the law's no-tension rule applies
};
static_assert(sizeof(ContactRecord) == 48, "three records per two cache lines");

namespace contact {
class Table;  // the engine's operations on the table: slots taken and freed, memory attached, renumbering
}

/// The contacts alive now, read by slot (ordered() lists the live ones by particle pair). The
/// engine keeps it (contact::Table); a reader needs only what is public here.
class Contacts {
 public:
  // per slot k < capacity()
  std::vector<ContactRecord> rec;
  std::vector<std::int32_t> i, j;  // particle indices, i < j for a pair; j < 0: wall -1 - j
  std::vector<double> t_begin;     // located begin t*, s
  std::vector<double> t_end;       // located end while released, s
  std::vector<double> law_state;   // state_size doubles per slot, as the law declares
  // the law's two coefficients (Interaction::coefficients) for each slot's pair, where some
  // interaction's depend on the pair's masses or radii (Interaction::coefficients_per_pair); empty
  // where none does: every contact's are then its interaction's, two per Model::interactions
  std::vector<double> pair_coef, law_coef;
  int state_size = 0;  // doubles of law state per slot (Model::contact_state_size), at most 32
  int parity = 0;      // which half of each record's overlap and force is committed

  std::size_t size() const { return live_; }
  std::size_t capacity() const { return rec.size(); }
  bool is_live(std::size_t k) const { return rec[k].status != ContactStatus::Free; }
  bool touching(std::size_t k) const { return rec[k].status == ContactStatus::Touching; }
  ContactStatus status(std::size_t k) const { return rec[k].status; }
  double overlap(std::size_t k) const { return rec[k].overlap[parity]; }
  double force(std::size_t k) const { return rec[k].force[parity]; }
  double largest_overlap(std::size_t k) const { return std::max(rec[k].max_overlap, overlap(k)); }
  double* state(std::size_t k) { return law_state.data() + k * static_cast<std::size_t>(state_size); }
  const double* state(std::size_t k) const { return law_state.data() + k * static_cast<std::size_t>(state_size); }
  /// Contact k's two law coefficients: its pair's, or its law's where no law's depend on the pair.
  const double* coefficients(std::size_t k) const {
    return pair_coefficients_ ? pair_coef.data() + 2 * k : law_coef.data() + 2 * rec[k].law;
  }
  /// Whether each slot keeps its pair's coefficients (pair_coef), and contact k's.
  bool has_pair_coefficients() const { return pair_coefficients_; }
  double* pair_coefficients(std::size_t k) { return pair_coef.data() + 2 * k; }
  const double* pair_coefficients(std::size_t k) const { return pair_coef.data() + 2 * k; }

  /// Live slots ordered by (i, j): a canonical order independent of slot numbers.
  std::vector<std::int32_t> ordered() const;
  /// The slot of the contact between particle i and j (j as in `j`), or -1. A linear search, for
  /// tests and tools; the engine keeps contacts with its neighbour list instead.
  std::int32_t find(std::int32_t a, std::int32_t b) const;

  // a fractional contact's memory: a History, or a young or an old slot of contiguous doubles
  // (fractional::Caputo's young and old slots). A contact of the vector overlap keeps one per
  // component of zeta, side by side: component c is history_of(k, c), and its young or old slot
  // starts c times its operator's stride into the contact's (memory_component).
  Memory memory_kind(std::size_t k) const { return static_cast<Memory>(rec[k].memory & 3); }
  std::size_t memory_slot(std::size_t k) const { return static_cast<std::size_t>(rec[k].memory >> 2); }
  bool has_history(std::size_t k) const { return memory_kind(k) == Memory::General; }
  bool has_young(std::size_t k) const { return memory_kind(k) == Memory::Young; }
  bool has_old(std::size_t k) const { return memory_kind(k) == Memory::Old; }
  fractional::History& history_of(std::size_t k, int c = 0) {
    return histories_[memory_slot(k) * history_group_ + static_cast<std::size_t>(c)];
  }
  const fractional::History& history_of(std::size_t k, int c = 0) const {
    return histories_[memory_slot(k) * history_group_ + static_cast<std::size_t>(c)];
  }
  double* young_of(std::size_t k) { return young_.data() + memory_slot(k) * young_stride_; }
  const double* young_of(std::size_t k) const { return young_.data() + memory_slot(k) * young_stride_; }
  // an old slot is a head (old_head_of) and its exponential states (old_of), in two pools at the
  // same slot: the heads, which the force's evaluation reads, lie dense
  double* old_of(std::size_t k) { return old_.data() + memory_slot(k) * old_stride_; }
  const double* old_of(std::size_t k) const { return old_.data() + memory_slot(k) * old_stride_; }
  double* old_head_of(std::size_t k) { return old_heads_.data() + memory_slot(k) * old_head_stride_; }
  const double* old_head_of(std::size_t k) const { return old_heads_.data() + memory_slot(k) * old_head_stride_; }
  std::size_t old_stride() const { return old_stride_; }
  std::size_t old_head_stride() const { return old_head_stride_; }
  std::size_t young_stride() const { return young_stride_; }

 private:
  friend class contact::Table;
  std::size_t live_ = 0;  // slots in use
  bool pair_coefficients_ = false;
  // the free slots, a bit each (a new contact takes one next to the contact the passes visit
  // before it: contact::Table::take), where a search for any free one starts, and how many
  // contacts found none near their place since the last renumbering
  std::vector<std::uint64_t> free_bits_;
  std::size_t free_cursor_ = 0;
  std::size_t displaced_ = 0;
  std::vector<fractional::History> histories_;  // history_group_ per General memory
  std::size_t history_group_ = 1;
  std::vector<std::int32_t> free_histories_;
  std::vector<double> young_;  // young slots, young_stride_ doubles each
  std::size_t young_stride_ = 0;
  std::vector<std::int32_t> free_young_;
  std::vector<double> old_;  // old slots' states, old_stride_ doubles each
  std::size_t old_stride_ = 0;
  std::vector<double> old_heads_;  // old slots' heads, old_head_stride_ doubles each
  std::size_t old_head_stride_ = 0;
  std::vector<std::int32_t> free_old_;
};

}  // namespace fracdem
