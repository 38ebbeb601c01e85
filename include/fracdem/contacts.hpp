#pragma once
// The contact table: every contact alive now, with its law state and its fractional history.
// Plain data, owned by the State; the logic that maintains it lives in src/contact/.
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "fractional/history.hpp"

namespace fracdem {

struct Contact {
  std::int32_t i = 0, j = 0;  // particle i; particle j >= 0 or wall -1 - j
  std::int32_t law = 0;       // index into Model::interactions
  std::int32_t history = -1;  // slot in ContactTable::histories (fractional laws), else -1
  double coef[2] = {0, 0};    // the law's coefficients for this pair (Interaction::coefficients)
  double t_begin = 0.0;       // located begin t*, s
  double t_end = 0.0;         // located end while separating (provisional), s
  double max_overlap = 0.0;   // m
  double overlap = 0.0;       // at the last committed step, m
  double force = 0.0;         // P at the last committed step, N
  double peak = 0.0;          // Walton-Braun: largest overlap of the load cycle, m
  // Released: no force, end not yet confirmed (src/simulation/contact_update.cpp). kOverlap: the
  // overlap returned to zero; a re-touch before the pair separates by eps continues this contact.
  // kTension: the no-tension rule cut the force at P = 0 while the overlap was still positive.
  enum Release : std::uint8_t { kTouching = 0, kOverlap = 1, kTension = 2 };
  std::uint8_t released = kTouching;
};

class ContactTable {
 public:
  std::vector<Contact> contacts;               // in a deterministic order
  std::vector<fractional::History> histories;  // slots; free ones listed in free_histories
  std::vector<std::int32_t> free_histories;

  static std::uint64_t key(std::int32_t i, std::int32_t j) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(i)) << 32) | static_cast<std::uint32_t>(j);
  }
  /// Index of the contact between i and j (j as in Contact), or -1.
  std::int32_t find(std::int32_t i, std::int32_t j) const {
    const auto it = index_.find(key(i, j));
    return it == index_.end() ? -1 : it->second;
  }
  std::int32_t add(const Contact& c);
  /// Remove contact k (its history slot is freed); the last contact takes its place.
  void remove(std::int32_t k);
  fractional::History& history_of(const Contact& c) { return histories[c.history]; }
  const fractional::History& history_of(const Contact& c) const { return histories[c.history]; }
  std::int32_t allocate_history();
  /// Rebuild the lookup after the vectors were replaced wholesale (checkpoint restore).
  void reindex();
  std::size_t size() const { return contacts.size(); }

 private:
  std::unordered_map<std::uint64_t, std::int32_t> index_;
};

}  // namespace fracdem
