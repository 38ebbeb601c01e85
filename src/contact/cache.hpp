#pragma once
// What a step works in besides the State: the neighbour list (with each pair's contact), each
// particle's wall contacts, and per-step scratch. Arrays grow but never shrink (MuJoCo's arena
// habit), so a step in steady state does not allocate. Nothing here is part of the results: it is
// rebuilt from the State after a resume, a re-sort or a change of the particle set.
#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "fracdem/model.hpp"
#include "fracdem/state.hpp"
#include "neighbor/box.hpp"
#include "neighbor/grid.hpp"
#include "neighbor/list.hpp"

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
  bool transit = false;  // apart at the step's end: it touched only inside the step
};

/// What one block of rows found in a pass (blocks are merged in order: the same result for every
/// thread count).
struct Block {
  std::vector<Candidate> begins;
  std::vector<Event> events;
  std::vector<std::int32_t> removals;  // contacts whose end is confirmed (the pair separated by eps)
  double work = 0.0, wall_work = 0.0;  // trapezoidal, of the contacts without events
  std::int32_t unstable = -1;          // a contact overlapping beyond the bound
  double unstable_overlap = 0.0;
  bool nonfinite = false;
  std::int32_t nonfinite_particle = -1;
  bool moved = false;  // some particle moved more than skin / 2 since the list was built
  double reach = 0.0;  // the largest displacement of a particle over the step, m
  void clear() {
    begins.clear(), events.clear(), removals.clear();
    work = wall_work = 0.0;
    unstable = -1, unstable_overlap = 0.0;
    nonfinite = false, nonfinite_particle = -1;
    moved = false;
  }
};

/// A contact's friction at the step's end (contact/friction.hpp): the tangential force on the
/// partner and the torques on i and on the partner (the springs themselves, the rolling torque
/// included, go into the contact's state, the half of the step in progress).
struct Tangent {
  Vec3 F, Ti, Tj;
};

/// An event the event-driven step predicts (eventdriven/step.cpp): at s (from the step's start),
/// particle i meets particle j (>= 0) or wall -1 - j, or reaches the edge of its bounding sphere;
/// valid while both still have the versions they had when it was predicted.
struct Predicted {
  double s;
  std::int32_t i, j;
  std::uint32_t ci, cj;
  // the earliest first, ties in a fixed order: the same sequence on every run
  bool operator>(const Predicted& o) const { return s != o.s ? s > o.s : (i != o.i ? i > o.i : j > o.j); }
};

struct Cache {
  bool ready = false;  // box, list and wall slots describe the State
  neighbor::Box box;
  neighbor::List list;
  std::vector<std::int32_t> wall_contact;                  // particle i, wall w: [i * nw + w], the contact or -1
  std::vector<std::int32_t> order, renamed, compact_from;  // renumbering the contacts at a rebuild
  std::vector<std::uint8_t> compact_done;
  std::vector<double> compact_aside;
  // the step's end: positions, velocities (Verlet: the half-step velocity until the last kick),
  // forces; external forces at its start and end
  std::vector<Vec3> x1, v1, f1, fe0, fe1;
  std::vector<Vec3> vp;   // Verlet with damping: the velocity predicted at the step's end
  std::vector<Vec3> F;    // per contact slot: P e at the step's end (the force on the partner)
  std::vector<Vec3> own;  // per particle: the force on it of its own contacts (upper slots, walls)
  // rotation: angular velocities (Verlet: the half step's until the last kick), torques at the
  // step's end, each particle's own contacts' torque on it, each contact's friction
  std::vector<Vec3> w1, t1, own_t;
  std::vector<Tangent> tangent;
  std::vector<std::uint8_t> row_mark;  // per particle: its own sum is to be formed again
  std::vector<std::int32_t> rows;
  std::vector<Block> blocks;
  std::vector<Event> events;
  std::vector<std::int32_t> removals, created;
  std::vector<std::size_t> offsets;                // per block: where its new contacts start
  std::vector<std::uint8_t> in_event;              // per contact slot: 1 while it is an event of this step (2: a begin)
  std::vector<std::int32_t> event_of;              // per contact slot: its event's index in `events` while in_event
  std::vector<std::vector<std::int32_t>> promote;  // per block of slots: histories to move to another pool
  fractional::History promoted;                    // scratch for one of them
  // RK4: each contact's force at the four stages, and the stages' particle arrays
  std::vector<std::array<Vec3, 4>> stage_force;
  std::vector<std::array<double, 4>> stage_work, stage_wall;
  // RK4 with friction: each contact's slip and rolling rates at the last stage, what they add up
  // to over the step (the springs' growth), and friction's work; stage angular velocities
  std::vector<std::array<Vec3, 2>> stage_rates, grown;
  std::vector<double> friction_work;
  std::vector<Vec3> W, AW, sumAW;
  std::vector<Vec3> X, V, A, sumV, sumA, path_x1, path_v1;
  // re-sorting and the particle set's changes
  neighbor::Grid grid;
  std::vector<std::pair<std::uint64_t, std::int32_t>> keys;
  std::vector<std::int32_t> from, where;
  std::vector<Vec3> tmp_vec;
  std::vector<double> tmp_double;
  std::vector<std::int32_t> tmp_int;
  std::vector<std::int64_t> tmp_id;
  std::vector<std::uint8_t> flags;
  // event-driven: each particle's own time in the step (s from its start), its version (what its
  // predictions were made with), its bounding sphere's centre and cell, its partners (sorted), the
  // particles of each cell by their centres, and the predicted events (a heap)
  std::vector<double> local_time;
  std::vector<std::uint32_t> version;
  std::vector<Vec3> ref;
  std::vector<std::int32_t> ref_cell, fresh;
  std::vector<std::vector<std::int32_t>> partners, members;
  std::vector<Predicted> heap;
};

}  // namespace fracdem::detail
