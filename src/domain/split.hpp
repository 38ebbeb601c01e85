#pragma once
// A run split between processes (domain decomposition). Each process owns the particles its brick
// holds (domain/bricks.hpp) and keeps, after them in its State, ghosts: copies of the particles
// other processes own within reach of its brick (State::ghosts). A contact with one partner owned
// here is computed here, one between two owners on both (the pair is oriented by id, the forces
// on a particle summed by partner id: both copies stay the same bits, and no history needs to be
// sent back). Every step the owners send their ghosts' copies their positions, velocities and
// forces (and spins), and inside the step the positions the events corrected; when some particle
// has moved half the skin since the split was made, it is made again: particles that left their
// brick move to its owner with every contact they are in, and the ghosts are chosen anew.
//
// Every call is collective: each process of the group calls it, in the same order.
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include "comm/comm.hpp"
#include "contact/workspace.hpp"
#include "domain/bricks.hpp"
#include "fracdem/events.hpp"
#include "fracdem/model.hpp"
#include "fracdem/state.hpp"

namespace fracdem::domain {

/// What a split run cannot do: the key and why, or nothing.
std::optional<Problem> split_refusal(const Model& m);

class Split {
 public:
  Split(const comm::Comm& comm, const Bricks& bricks) : comm_(comm), bricks_(bricks) {}

  /// Make st, the whole State (the same on every process), this process's share of it.
  void start(const Model& m, State& st);
  /// One step of the whole run. A failure on any process (UnstableError, LeftDomainError, or any
  /// other) is thrown on every one, with the message of the lowest rank that failed (a particle
  /// that left the domain: the smallest id), and leaves the States as a failed step leaves one.
  void step(const Model& m, State& st);
  /// The whole State, at the root (elsewhere an empty one), with the contacts' ends since the last call
  /// in the order one process logs them. Counters and work integrals are the run's.
  State gather(const Model& m, State& st);

  /// The contacts' ends since the last gather (what the outputs write: a begin is in its end's
  /// record), at the root (elsewhere none), in the order one process logs them (what gather gives
  /// in the State's events).
  std::vector<ContactEvent> gather_events();
  /// The events st logged (a step that stopped the run keeps them there) into those the next
  /// gather gives.
  void keep_events(State& st);
  /// Particles in the whole run; contacts touching in it now.
  std::int64_t particles(const State& st) const;
  std::int64_t touching(const State& st) const;
  const Bricks& bricks() const { return bricks_; }
  /// What this process's share of the communication cost it so far.
  struct Traffic {
    std::int64_t splits = 0;       // how often the split was made
    double step_seconds = 0.0;     // in the steps' exchanges and agreements (waiting for the others included)
    double split_seconds = 0.0;    // making the split (moving particles, choosing and sending ghosts)
    std::int64_t step_bytes = 0;   // sent in the steps' exchanges
    std::int64_t split_bytes = 0;  // sent making the split
    std::int64_t ghosts = 0;       // held now
    double imbalance = 0.0;        // the load's imbalance after each split (domain/balance.hpp), summed
    std::int64_t measured = 0;     // how many were summed
    std::int64_t rebalances = 0;   // how often the bricks were re-cut
  };
  Traffic traffic(const State& st) const {
    Traffic t = traffic_;
    t.ghosts = static_cast<std::int64_t>(st.ghosts);
    return t;
  }

 private:
  void resplit(const Model& m, State& st, bool first);
  // the split's load measured; the bricks re-cut and the split made again where it drifted
  void balance(const Model& m, State& st);
  void ghosts(const Model& m, State& st);
  // the owners' values of per-particle arrays into the ghosts' copies
  void send_ghosts(std::initializer_list<std::vector<Vec3>*> arrays) const;
  void halo(State& st, bool moved);
  // what the step's changes to the particle set carried in and out, into the run's integrals
  void settle(State& st) const;
  // after the step's changes: the shear's work, then the halo (or, where the set `changed`, the split)
  void end_step(const Model& m, State& st, bool moved, bool changed = false);
  // the power through Lees-Edwards' gradient faces, over every process's contacts
  double shear_power(const Model& m, const State& st) const;
  // inside the step: the ghosts' positions at its end as their owners' events corrected them
  void corrected(const State& st, const contact::Workspace& c, std::vector<Vec3>& x1) const;

  struct Logged {
    std::int64_t step;
    std::int32_t phase;  // 0: the step's own; 1: the ends of particles removed after it
    ContactEvent e;
  };

  const comm::Comm& comm_;
  Bricks bricks_;
  std::vector<std::vector<std::int32_t>> send_;  // per rank: the rows sent to it as ghosts
  std::vector<std::size_t> from_;                // per rank: where its ghosts begin here (and the end)
  std::vector<Vec3> at_split_;                   // the owned particles' positions when the split was made
  double reach_ = 0.0;                           // how far from a brick a ghost is taken
  bool due_ = false;                             // make the split again before the next step
  bool rebalancing_ = false;                     // in the split that follows a re-cut
  double balanced_ = 1.0;                        // the imbalance after the last re-cut
  double split_time_ = 0.0;                      // s: when the split was made
  std::optional<double> shear_power_;            // W: Lees-Edwards' at the State's time
  mutable Traffic traffic_;
  mutable std::vector<std::string> out_, in_;  // the step's messages (their storage kept)
  mutable std::vector<std::size_t> sizes_;
  mutable std::vector<std::uint8_t> pushed_;
  std::vector<Logged> log_;  // the contacts' ends since the last gather
  std::uint8_t word_ = 0;    // the root's word of the last step
  std::string events_out_;   // gather_events' storage
  std::vector<Logged> events_in_;
  // how many of the events st holds the step logged (those after them: removals'); all if none
  std::size_t own_events_ = static_cast<std::size_t>(-1);
};

}  // namespace fracdem::domain
