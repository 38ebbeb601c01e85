#pragma once
// What the contact passes work in besides the State: the neighbour list (with each pair's
// contact), each particle's wall contacts, the passes' scratch and the step's end. Nothing here is
// part of the results: it is rebuilt from the State after a resume, a re-sort or a change of the
// particle set.
#include <cstdint>
#include <functional>
#include <vector>

#include "contact/scratch.hpp"
#include "core/exact_sum.hpp"
#include "fracdem/contacts.hpp"
#include "neighbor/box.hpp"
#include "neighbor/list.hpp"

namespace fracdem::contact {

/// What a run split between processes (State::ghosts, domain/split.hpp) hooks into a step; empty
/// on one process.
struct SplitHooks {
  // sets the ghosts' positions at the step's end, once the events have corrected them, to their
  // owners' (the events of theirs this process does not see moved them too), before the event
  // contacts' end states are computed
  std::function<void(std::vector<Vec3>& x1)> corrected;
  // RK4: sets the ghosts' accelerations (and spin accelerations, where given) at a stage to their
  // owners' (their contacts with particles this process does not hold pushed them too), so that
  // the next stage starts every copy from the same values
  std::function<void(std::vector<Vec3>& a, std::vector<Vec3>* aw)> stage;
  // once nothing of the step can fail any more, before it commits: the processes agree that each
  // one's step succeeded (a process that failed makes the others roll theirs back)
  std::function<void()> before_commit;
  // the walls' loads for the servo walls: each process's exact sums (per wall: force, torque) made
  // the sums over all of them
  std::function<void(std::vector<core::ExactSum>&)> reduce_walls;
  // the positions the split was made at (null: none): the closing kick says (moved) whether some
  // owned particle would end the next step more than `reach` from its own (Verlet's drift from the
  // step's end; a particle wrapped through a periodic side counts)
  const std::vector<Vec3>* from = nullptr;
  double reach = 0.0;
  bool moved = false;
};

struct Workspace {
  bool ready = false;         // box, list and wall slots describe the State
  bool renumber_due = false;  // the list was rebuilt inside a step: renumber before the next
  neighbor::Box box;          // at the step's end (between steps: at the State's time)
  neighbor::Box box0;         // at the step's start (Lees-Edwards images slide inside the step)
  neighbor::List list;
  std::vector<std::int32_t> wall_contact;  // particle i, wall w: [i * nw + w], the contact or -1
  Scratch pass;                            // the passes' own
  StepEnd end;                             // the step's end, until commit
  SplitHooks split;                        // a run split between processes (empty on one)
};

/// The boxes of a step from t0 to t1.
inline void box_for_step(Workspace& c, double t0, double t1) {
  c.box0 = c.box.at(t0);
  c.box = c.box.at(t1);
}

/// The parity the step in progress writes to.
inline int next(const Contacts& ct) { return 1 - ct.parity; }

}  // namespace fracdem::contact
