#pragma once
// What changes during a run. A checkpoint is this State, nothing more (plus the cache, which is
// rebuilt and never affects results).
#include <cstdint>
#include <memory>
#include <vector>

#include "fracdem/contacts.hpp"
#include "fracdem/events.hpp"
#include "fracdem/vec.hpp"

namespace fracdem {

namespace detail {
struct Cache;  // neighbour structures and scratch (src/simulation/cache.hpp)
}

struct State {
  std::int64_t step = 0;  // steps taken since the model's start time
  double time = 0.0;      // start_time + step * dt, s
  std::vector<Vec3> x;    // position, m (np)
  std::vector<Vec3> v;    // velocity, m/s (np)
  std::vector<Vec3> f;    // total force at `time`, N (np): Verlet's first half kick needs it
  ContactTable contacts;
  std::vector<ContactEvent> events;  // since the sink last drained them
  // running integrals since the start (diagnostics)
  double contact_work = 0.0;   // sum over contacts of int P d(delta), J
  double external_work = 0.0;  // work of gravity, body forces and moving walls on particles, J
  double initial_kinetic = 0.0;
  std::int64_t contacts_begun = 0, contacts_ended = 0;

  State();
  ~State();
  State(const State&);
  State& operator=(const State&);
  State(State&&) noexcept;
  State& operator=(State&&) noexcept;

  std::unique_ptr<detail::Cache> cache;  // never part of the result
};

}  // namespace fracdem
