#pragma once
// Particles moving from one State to another (one process's to another's): each with every field
// it has and every contact it is in, histories however long, as bytes. A pair's contact travels
// with both its particles; the State that receives them keeps it once, where both partners are
// there, and as it was (the same bits). Nothing is logged: a move is not an end or a begin.
#include <cstdint>
#include <string>
#include <vector>

#include "fracdem/model.hpp"
#include "fracdem/state.hpp"

namespace fracdem::domain {

/// The particles at `rows` of st, with their contacts (partners named by id) unless not
/// `with_contacts`, as bytes.
std::string pack_particles(const Model& m, const State& st, const std::vector<std::int32_t>& rows,
                           bool with_contacts = true);

/// Add the particles in `bytes` (from pack_particles, for the same Model) to st, and the contacts
/// they carry whose partners are both in st now and which st does not hold already. Returns how
/// many particles were added. Throws std::invalid_argument on bytes that do not decode, or on a
/// particle st holds already. `as_ghosts`: the particles are ghosts (State::ghosts grows by them),
/// and of their contacts only those with a particle st owns are kept.
std::size_t unpack_particles(const Model& m, State& st, const std::string& bytes, bool as_ghosts = false);

/// Of the contacts in `bytes` (from pack_particles; its particles all in st now), add those whose
/// partners are both here, one of them owned (not a ghost), and which st does not hold already.
/// Returns how many were added. Throws std::invalid_argument as unpack_particles does.
std::size_t unpack_contacts(const Model& m, State& st, const std::string& bytes);

/// Take the particles with flag[i] != 0 out of st, with every contact they are in (a move: no
/// contact ends, no particle counts as removed).
void drop_particles(State& st, const std::vector<std::uint8_t>& flag);

}  // namespace fracdem::domain
