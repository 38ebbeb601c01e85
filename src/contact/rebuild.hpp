#pragma once
// The workspace made to describe the State: the box, the neighbour list, the wall slots, and the
// contacts renumbered in the order the passes visit them.
#include <cstdint>
#include <vector>

#include "contact/workspace.hpp"
#include "fracdem/model.hpp"
#include "fracdem/state.hpp"

namespace fracdem::contact {

/// The workspace describes the State (list, wall slots), built at positions x if it did not.
void prepare(const Model& m, State& st, Workspace& c);
/// Rebuild the neighbour list at positions x and point its slots at the State's contacts; then
/// renumber them, unless `renumber_now` is false: a stage holding scratch by contact slot (RK4's
/// stages, inside a step) leaves that to Workspace::renumber_due.
void rebuild(const Model& m, State& st, Workspace& c, const std::vector<Vec3>& x, bool renumber_now = true);
/// Renumber the contacts in the order the passes visit them (each row's pairs, then its walls),
/// so that the passes stream through the contact records.
void renumber(const Model& m, State& st, Workspace& c);
/// Whether the new contacts that found no free slot near their place since the last renumbering
/// (Table::take, Table::displaced) are more than one in 32 of the contacts and particles together
/// (a renumbering reads every particle's row): then the passes gain from renumbering them.
bool scattered(State& st);
/// The two list slots (or the wall slot) of contact k: set to `value` (`walls`: the walls' count,
/// the wall slots' stride).
void point_slots(const Contacts& ct, std::size_t walls, Workspace& c, std::int32_t k, std::int32_t value);
inline void point_slots(const Model& m, const State& st, Workspace& c, std::int32_t k, std::int32_t value) {
  point_slots(st.contacts, m.walls.size(), c, k, value);
}

}  // namespace fracdem::contact
