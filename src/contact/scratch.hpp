#pragma once
// The contact passes' own scratch (contact/pass.hpp): what a pass found, per block of rows and per
// contact slot, kept between the passes of one step. Arrays grow but never shrink, so a step in
// steady state does not allocate.
#include <array>
#include <cstdint>
#include <vector>

#include "contact/table.hpp"
#include "core/exact_sum.hpp"
#include "core/permute.hpp"
#include "fracdem/history.hpp"
#include "fracdem/model.hpp"
#include "walls/motion.hpp"

namespace fracdem::detail {

/// A contact whose overlap changes sign in the step, or whose release state changes: located on
/// the integrator's path (Algorithm 1), then its force integrated over the part of the step it
/// really acts.
struct Event {
  // Engage: a contact released by the no-tension rule presses again (its force turns positive);
  // Transit: a pair that touches only inside the step (apart at both its ends)
  enum Kind : std::uint8_t { Begin, End, Retouch, Tension, Engage, Transit };
  std::int32_t k = -1;  // contact slot
  Kind kind = Begin;
  bool active0 = false;         // touching at t0: the integrator sampled its force there
  bool cut = false;             // Begin, Retouch or Engage whose force at the step's end is not positive under
                                // the no-tension rule: released at the step's end
  double from = 0.0, to = 0.0;  // s: where its force acts in the step
  Vec3 impulse, moment;         // int P e ds and int (dt - s) P e ds over [from, to]
  double work = 0.0;            // int P d(overlap); before the quadrature (Tension): the trial force at dt
  double wall_work = 0.0;       // int P n.u ds for a moving wall (external work)
  double peak = 0.0;            // Transit: the largest overlap on the path, m
  /// s of its newest committed history sample: a fresh contact's begin, else the step's start
  double h0() const { return kind == Begin || kind == Transit ? from : 0.0; }
  bool fresh() const { return kind == Begin || kind == Transit; }
};

/// A particle pair (or particle-wall pair, j < 0) that touches at the step's end without a contact.
struct Candidate {
  std::int32_t i, j;
  std::int32_t at = -1;  // its slot in row i of the neighbour list (-1: a wall)
  bool transit = false;  // apart at the step's end: it touched only inside the step
};

/// What one block of rows found in a pass (blocks are merged in order: the same result for every
/// thread count).
struct Block {
  std::vector<Candidate> begins;
  std::vector<Event> events;
  std::vector<std::int32_t> removals;  // contacts whose end is confirmed (the pair separated by eps)
  double work = 0.0, wall_work = 0.0;  // the row in hand's, trapezoidal, of its contacts without events
  std::int32_t unstable = -1;          // a contact overlapping beyond the bound
  double unstable_overlap = 0.0;
  void clear() {
    begins.clear(), events.clear(), removals.clear();
    work = wall_work = 0.0;
    unstable = -1, unstable_overlap = 0.0;
  }
};

/// A contact's friction at the step's end (contact/friction.hpp): the tangential force on the
/// partner and the torques on i and on the partner (the springs themselves, the rolling torque
/// included, go into the contact's state, the half of the step in progress).
struct Tangent {
  Vec3 F, Ti, Tj;
};

}  // namespace fracdem::detail

namespace fracdem::contact {

/// Rows per block of a pass over particles: the blocks are fixed, whatever the thread count.
constexpr std::size_t kRowsPerBlock = 256;

inline std::size_t block_count(std::size_t n) { return (n + kRowsPerBlock - 1) / kRowsPerBlock; }

/// Renumbering the contacts at a rebuild (contact::Table::compact's arguments).
struct Renumbering {
  std::vector<std::int32_t> order;    // the slots in the order the passes visit them
  std::vector<std::int32_t> renamed;  // per old slot: its new one
  CompactScratch compact;
};

/// What the passes of one step pass on to each other.
struct Scratch {
  Renumbering renumbering;
  std::vector<Vec3> F;                   // per contact slot: P e at the step's end (the force on the partner)
  std::vector<Vec3> own;                 // per particle: the force on it of its own contacts (upper slots, walls)
  std::vector<Vec3> own_t;               // per particle: its own contacts' torque on it
  std::vector<detail::Tangent> tangent;  // per contact slot: its friction
  // per particle: the step's contact work of its own contacts (walls' included) and the external
  // work on it (the integrators add their events' and the external forces'; commit adds both to
  // the particle's shares)
  std::vector<double> row_work, row_external;
  std::vector<std::uint8_t> row_mark;                       // per particle: its own sum is to be formed again
  std::vector<std::int32_t> rows;                           // the rows so marked
  std::vector<detail::Block> blocks;                        // what classify found, per block of rows
  std::vector<detail::Event> events;                        // the step's events, in block order, the new contacts' last
  std::vector<std::int32_t> removals;                       // confirmed ends, in row order
  std::vector<std::int32_t> created;                        // the new contacts' slots
  std::vector<std::size_t> offsets;                         // per block: where its new contacts start
  std::vector<std::size_t> event_offsets, removal_offsets;  // per block: where its events, its removals start
  core::SortScratch sorting;                                // the events and removals sorted by their pairs' ids
  std::vector<std::uint8_t> in_event;              // per contact slot: 1 while it is an event of this step (2: a begin)
  std::vector<std::int32_t> event_of;              // per contact slot: its event's index in `events` while in_event
  std::vector<std::vector<std::int32_t>> promote;  // per block of slots: histories to move to another pool
  std::array<fractional::History, 3> promoted;     // scratch for one of them (a History per component)
  std::vector<walls::Pose> poses0, poses1;         // per wall: its pose at the step's start and end
};

/// The step's end as the integrator forms it and commit takes it into the State: positions,
/// velocities (Verlet: the half-step velocity until the last kick), forces, angular velocities
/// (Verlet: the half step's until the last kick), torques.
struct StepEnd {
  std::vector<Vec3> x1, v1, f1, w1, t1;
};

}  // namespace fracdem::contact
