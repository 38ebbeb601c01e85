#pragma once
// The neighbour list (a Verlet list with skin, built from linked cells): row i holds every
// particle j != i whose surface gap was below `skin` at the build, sorted by the partners' ids,
// so that a row's pairs come in an order that depends neither on the list's history nor on where
// the particles are in memory (nor, later, on which process holds them). Each slot also holds
// the contact between its two particles (-1 for none): the pair (i, j), id i < id j, has a slot
// in both rows, and both name the same contact. A contact is thus found from its pair in O(1) in
// the step, and its force gathered by both particles in an order fixed by ids.
//
// The list stays valid until some particle has moved more than skin / 2 since the build: then no
// pair can have come closer than touching unlisted. Under Lees-Edwards shear the images through
// the gradient faces slide too: (skin - how far they slid) / 2 then.
#include <cstdint>
#include <vector>

#include "fracdem/contacts.hpp"
#include "neighbor/box.hpp"
#include "neighbor/grid.hpp"

namespace fracdem::neighbor {

class List {
 public:
  /// Every pair with |x_j - x_i| < r_i + r_j + skin (minimum image). Rows are built in parallel,
  /// each independently: the result does not depend on the thread count.
  /// Rows ordered by `id` (empty: by index, for tools and tests). Particles from `owned` on are
  /// ghosts (copies of particles another process owns, State::ghosts): no pair of two is listed.
  void build(const Box& box, const std::vector<Vec3>& x, const std::vector<double>& radius, double skin, int threads,
             const std::vector<std::int64_t>& id = {}, std::size_t owned = SIZE_MAX);
  /// Point every pair contact's two slots at it (the rest -1). Throws std::logic_error if a
  /// contact's pair is not in the list (an engine invariant).
  void attach(const Contacts& contacts);
  /// Point the pair (i, j)'s slots in both rows at contact k (-1: none); `at`, when known, is
  /// j's slot in row i. Pairs apart may be pointed from several threads at once.
  void point(std::int32_t i, std::int32_t j, std::int32_t k, std::int32_t at = -1);
  /// Each slot's contact k renamed to renamed[k] (the contacts renumbered).
  void rename(const std::vector<std::int32_t>& renamed, int threads);
  std::int32_t contact(std::size_t s) const { return contact_[s]; }
  const std::int32_t* contacts() const { return contact_.data(); }
  /// How many of row i's slots below row_upper(i) hold a contact: a pass over what the partners
  /// with lower ids found stops after them, and skips a row without any (most rows, in a gas).
  std::int32_t lower_contacts(std::size_t i) const { return lower_[i]; }
  /// The squared displacement since the build beyond which the list is stale, at the box's time.
  double stale2(const Box& box) const {
    const double h = 0.5 * (skin - box.slid_since(built_at));
    return h > 0.0 ? h * h : -1.0;
  }

  std::size_t rows() const { return upper_.size(); }
  std::int32_t row_begin(std::size_t i) const { return start_[i]; }
  std::int32_t row_upper(std::size_t i) const { return upper_[i]; }  // first slot with id above i's
  std::int32_t row_end(std::size_t i) const { return start_[i + 1]; }
  std::size_t slots() const { return partner.size(); }
  /// The slot of partner j in row i, or -1.
  std::int32_t slot(std::int32_t i, std::int32_t j) const;

  /// The cells a build bins the particles into. Nothing a later use of the list reads is in them,
  /// so other binnings between builds (the re-sort, insertions) work in them too.
  Grid& cells() { return grid_; }

  std::vector<std::int32_t> partner;  // per slot

  std::vector<Vec3> x_ref;  // positions at the build
  double built_at = 0.0;    // the box's time at the build (Lees-Edwards images slide after it)
  double skin = 0.0;
  std::int64_t builds = 0;
  bool valid = false;  // false: rebuild before use (new run, resume, particles added or moved in memory)

 private:
  std::int64_t key(std::int32_t j) const { return id_.empty() ? j : id_[j]; }
  void set(std::size_t i, std::int32_t s, std::int32_t k);
  std::vector<std::int32_t> contact_;  // per slot: the pair's contact, or -1
  std::vector<std::int32_t> start_, upper_;
  std::vector<std::int32_t> lower_;  // per row: its lower slots holding a contact (lower_contacts)
  std::vector<std::int64_t> id_;     // the ids at the build (empty: rows by index)
  std::vector<Vec3> wrapped_;        // (Lees-Edwards) the positions wrapped into the box, for binning
  Grid grid_;
};

}  // namespace fracdem::neighbor
