#pragma once
// Permutations applied in place, cycle by cycle (no second copy of the data), and sorts by a key
// computed once per element: the contact slab's renumbering and the step's events.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/parallel.hpp"

namespace fracdem::core {

/// Apply a permutation in place: position q takes what was at from[q] (q < count). move(to, src)
/// moves one element; index `count` stands for a value set aside. ahead(src) is told, kAhead moves
/// before move reads it, each source a cycle will read (to ask the cache for it: a cycle's reads
/// jump about an array that need not fit in the cache, and each would wait for memory).
template <class Move, class Ahead>
void permute(const std::vector<std::int32_t>& from, std::vector<std::uint8_t>& done, std::size_t count, Move&& move,
             Ahead&& ahead) {
  constexpr int kAhead = 16;
  done.assign(count, 0);
  for (std::size_t s0 = 0; s0 < count; ++s0) {
    if (done[s0] || static_cast<std::size_t>(from[s0]) == s0) continue;
    move(count, s0);  // s0's value aside
    std::size_t at = s0, lead = s0;
    for (int q = 0; q < kAhead; ++q) ahead(lead = static_cast<std::size_t>(from[lead]));
    for (;;) {
      done[at] = 1;
      const auto src = static_cast<std::size_t>(from[at]);
      if (src == s0) {
        move(at, count);  // the value set aside
        break;
      }
      ahead(lead = static_cast<std::size_t>(from[lead]));  // (past the cycle's end: it goes round again)
      move(at, src);
      at = src;
    }
  }
}

template <class Move>
void permute(const std::vector<std::int32_t>& from, std::vector<std::uint8_t>& done, std::size_t count, Move&& move) {
  permute(from, done, count, move, [](std::size_t) {});
}

/// The vector v permuted in place: v[q] takes what was at from[q] (from: a permutation of v's places).
template <class T>
void permute(std::vector<T>& v, const std::vector<std::int32_t>& from, std::vector<std::uint8_t>& done) {
  const std::size_t n = from.size();
  T aside{};
  permute(from, done, n,
          [&](std::size_t to, std::size_t src) { (to == n ? aside : v[to]) = src == n ? aside : v[src]; });
}

/// A key of two integers and the element's place, for sorting elements whose key is costly to
/// read (a comparison that looks the key up reads four arrays at random).
struct PairKey {
  std::int64_t a, b;
  std::int32_t at;
  bool operator<(const PairKey& o) const { return a != o.a ? a < o.a : b < o.b; }
};

/// What sort_by_key works in, kept by the caller so that repeated sorts do not allocate.
struct SortScratch {
  std::vector<PairKey> keys;
  std::vector<std::int32_t> from;
  std::vector<std::uint8_t> done;
};

/// v sorted by key(element) (distinct for distinct elements: the order is then unique). Up to
/// `most` elements, each key is computed once (on `threads`) and the keys sorted; beyond (a spike,
/// whose keys would add to the run's peak memory), v is sorted in place, computing keys as it compares.
template <class T, class Key>
void sort_by_key(std::vector<T>& v, SortScratch& s, std::size_t most, int threads, Key&& key) {
  const std::size_t n = v.size();
  if (n > most) {
    std::sort(v.begin(), v.end(), [&](const T& x, const T& y) { return key(x) < key(y); });
    return;
  }
  s.keys.resize(n);
  parallel_for(n, threads, [&](std::size_t q) {
    s.keys[q] = key(v[q]);
    s.keys[q].at = static_cast<std::int32_t>(q);
  });
  if (std::is_sorted(s.keys.begin(), s.keys.end())) return;
  std::sort(s.keys.begin(), s.keys.end());
  s.from.resize(n);
  for (std::size_t q = 0; q < n; ++q) s.from[q] = s.keys[q].at;
  permute(v, s.from, s.done);
}

}  // namespace fracdem::core
