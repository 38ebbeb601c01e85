#pragma once
// The neighbour list's count per row of the contacts in its lower slots (neighbor::List::lower_contacts,
// which lets the closing pass stop early) against what the slots hold, and each pair contact in
// one row's lower slots. Nothing is checked while the cache does not describe the State (after
// particles were removed or added, before the next step's rebuild).
#include <gtest/gtest.h>

#include <string>

#include "fracdem/state.hpp"
#include "neighbor/list.hpp"
#include "simulation/cache.hpp"

namespace fracdem::testing {

/// The pair contacts counted, or -1 after a failure reported at `where`.
inline std::int64_t lower_counts_checked(const State& st, const std::string& where) {
  if (!st.cache || !st.cache->contact.ready) return 0;
  const neighbor::List& list = st.cache->contact.list;
  std::int64_t pairs = 0, lower = 0;
  for (std::size_t k = 0; k < st.contacts.capacity(); ++k) pairs += st.contacts.is_live(k) && st.contacts.j[k] >= 0;
  for (std::size_t i = 0; i < list.rows(); ++i) {
    std::int32_t held = 0;
    for (auto s = list.row_begin(i); s < list.row_upper(i); ++s) held += list.contact(s) >= 0;
    if (held != list.lower_contacts(i)) {
      ADD_FAILURE() << where << ", row " << i << ": " << list.lower_contacts(i) << " counted, " << held << " held";
      return -1;
    }
    lower += held;
  }
  if (lower != pairs) {
    ADD_FAILURE() << where << ": " << lower << " contacts in lower slots, " << pairs << " pair contacts";
    return -1;
  }
  return lower;
}

}  // namespace fracdem::testing
