#pragma once
// The capacity of arrays whose size follows the run: grown to exactly what a policy of their own
// asks (the contact slab's 1.5x, a count of slots), and given back after a spike. std::vector
// would round a growth up to twice the old size, and keep forever the high-water mark of a step
// in which every touching pair of a lattice begins: at 10^5 particles, tens of megabytes.
#include <algorithm>
#include <cstddef>
#include <vector>

namespace fracdem::core {

/// v resized to n (new elements `fill`) with capacity exactly n when it must grow.
template <class T>
void grow(std::vector<T>& v, std::size_t n, const T& fill = T{}) {
  if (n > v.capacity()) v.reserve(n);
  v.resize(n, fill);
}

/// Room for `more` elements after v's, growing by half its capacity at least (not doubling).
template <class T>
void reserve_more(std::vector<T>& v, std::size_t more) {
  if (v.size() + more > v.capacity()) v.reserve(std::max(v.size() + more, v.capacity() + v.capacity() / 2));
}

/// Whether v has room for over a mebibyte and for more than eight times n elements.
template <class T>
bool holds_far_more(const std::vector<T>& v, std::size_t n) {
  return v.capacity() * sizeof(T) > (std::size_t{1} << 20) && v.capacity() > 8 * n;
}

/// Whether v holds over a mebibyte for more than eight times its elements: the arrays of a step's
/// findings after a step that found far more than is usual.
template <class T>
bool oversized(const std::vector<T>& v) {
  return holds_far_more(v, v.size());
}

/// v's memory given back when it is oversized (room kept for twice its elements).
template <class T>
void trim(std::vector<T>& v) {
  if (!oversized(v)) return;
  std::vector<T> kept;
  kept.reserve(2 * v.size());
  kept.assign(v.begin(), v.end());
  v.swap(kept);
}

/// How many findings of a step (events, ends, log entries) among n particles are a spike, as in a
/// lattice's first step, which begins 1.5 contacts per particle: more than a quarter of n. A
/// spike's memory is given back rather than kept for the steps after it.
inline std::size_t spike_above(std::size_t n) { return n / 4; }

/// v resized to n elements that are to be overwritten: when it holds over a mebibyte for more than
/// eight times n, a fresh array of n in place of its memory (nothing copied).
template <class T>
void fit(std::vector<T>& v, std::size_t n) {
  if (holds_far_more(v, n)) std::vector<T>().swap(v);
  v.resize(n);
}

/// v emptied, as a sink that has taken its elements does; its memory given back, without copying
/// what is thrown away, when it has room for more than `most` elements (what a spike left it).
template <class T>
void drain(std::vector<T>& v, std::size_t most) {
  if (v.capacity() <= most) {
    v.clear();
    return;
  }
  std::vector<T>().swap(v);
}

}  // namespace fracdem::core
