#pragma once
// What changes during a run. A checkpoint is this State, nothing more (the cache beside it holds
// the neighbour list and scratch, which are rebuilt and never change results).
#include <cstdint>
#include <memory>
#include <vector>

#include "fracdem/contacts.hpp"
#include "fracdem/events.hpp"
#include "fracdem/particles.hpp"
#include "fracdem/walls.hpp"

namespace fracdem {

namespace detail {
struct Cache;  // neighbour list and per-step scratch (src/simulation/cache.hpp)

/// Owns a State's cache. A copy is a fresh, empty cache (the cache never changes results, and is
/// rebuilt from the State it goes with); a moved-from handle holds none.
class CacheHandle {
 public:
  CacheHandle();
  ~CacheHandle();
  CacheHandle(const CacheHandle&);
  CacheHandle& operator=(const CacheHandle&);
  CacheHandle(CacheHandle&&) noexcept;
  CacheHandle& operator=(CacheHandle&&) noexcept;

  Cache* get() const { return cache_.get(); }
  Cache& operator*() const { return *cache_; }
  Cache* operator->() const { return cache_.get(); }
  explicit operator bool() const { return cache_ != nullptr; }
  /// A fresh, empty cache in place of the one held (or none).
  void renew();

 private:
  std::unique_ptr<Cache> cache_;
};
}  // namespace detail

struct State {
  std::int64_t step = 0;  // steps taken since the model's start time
  double time = 0.0;      // start_time + step * dt, s
  Particles particles;
  std::int64_t next_id = 0;  // the id the next inserted particle takes
  Contacts contacts;
  std::vector<ContactEvent> events;  // since the sink last drained them
  // whether step() logs the contacts' begins besides their ends (and removals): a sink that takes
  // the ends only, as the output files do, turns it off (a lattice's first step begins 1.5 contacts
  // per particle). Not part of a checkpoint: a State read back logs both.
  bool log_begins = true;
  // running integrals since the start (diagnostics), besides what the particles alive hold
  // (Particles::contact_work, external_work): the removed particles' shares, the shear's work
  // through the Lees-Edwards faces, the event-driven integrator's; Diagnostics gives the totals
  double contact_work = 0.0;   // sum over contacts of int P d(delta), J
  double external_work = 0.0;  // work of gravity, body forces, moving walls and the shear on particles, J
  double initial_kinetic = 0.0;
  double removed_kinetic = 0.0;   // kinetic energy carried out by removed particles, J
  double inserted_kinetic = 0.0;  // kinetic energy brought in by inserted particles, J
  std::int64_t contacts_begun = 0, contacts_ended = 0;
  std::vector<std::int64_t> inserted;  // per Model::inserters: particles placed so far
  std::int64_t particles_removed = 0;
  std::vector<WallState> walls;  // per Model::walls (the servo walls' motion)
  // A run split between processes: the last `ghosts` particles are copies of particles other
  // processes own, there for their contacts with this one's (no contact between two ghosts, none
  // with a wall; their own results are the owners'). 0 in a run on one process.
  std::size_t ghosts = 0;
  std::size_t owned() const { return particles.size() - ghosts; }
  bool owns(std::int32_t index) const { return static_cast<std::size_t>(index) < owned(); }

  /// The index of particle `id` now, or -1 if it is not (or no longer) in the run.
  std::int32_t index_of(std::int64_t id) const {
    return id >= 0 && static_cast<std::size_t>(id) < index_of_id.size() ? index_of_id[id] : -1;
  }
  /// Position and velocity of particle `id` (which must be in the run).
  const Vec3& position(std::int64_t id) const { return particles.x[index_of(id)]; }
  const Vec3& velocity(std::int64_t id) const { return particles.v[index_of(id)]; }
  /// id -> index, kept by the engine (rebuilt from particles.id when they move in memory).
  std::vector<std::int32_t> index_of_id;
  void reindex();

  detail::CacheHandle cache;  // never part of the result (a copy of the State gets a fresh one)
};

}  // namespace fracdem
