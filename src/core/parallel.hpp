#pragma once
// Loops over particles or contacts whose iterations write disjoint data: run on `threads` OpenMP
// threads when asked and worth it, as a plain loop otherwise (no runtime call at all). Anything
// whose order matters (sums, table edits) stays outside, in a fixed order: results are the same
// bits for every thread count.
#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/exact_sum.hpp"

namespace fracdem::core {

/// Below this many iterations one thread does the work: a parallel region costs microseconds.
constexpr std::size_t kParallelMin = 256;
/// The same for loops over a step's events, whose iterations each cost a microsecond or so (an
/// event located on its path and its force integrated, a contact's geometry formed again): a
/// step of a few dozen events is worth two threads, and a gas in steady state has no more.
constexpr std::size_t kParallelMinEvents = 16;

template <class F>
void parallel_for(std::size_t n, int threads, F&& body, std::size_t min = kParallelMin) {
  if (threads <= 1 || n < min) {
    for (std::size_t i = 0; i < n; ++i) body(i);
    return;
  }
#pragma omp parallel for schedule(static) num_threads(threads)
  for (std::size_t i = 0; i < n; ++i) body(i);
}

/// parallel_for over a step's events (or its confirmed ends), from kParallelMinEvents of them on.
template <class F>
void parallel_for_events(std::size_t n, int threads, F&& body) {
  parallel_for(n, threads, std::forward<F>(body), kParallelMinEvents);
}

namespace detail {

/// The blocks one thread has left of its run, [front, back) packed in one word (front in the low
/// half) so that its owner, taking from the front, and a thief, taking from the back, claim a
/// block each with one compare-and-swap and never the same one.
struct alignas(64) BlockRun {
  std::atomic<std::uint64_t> left{0};
  static std::uint64_t pack(std::uint64_t front, std::uint64_t back) { return front | back << 32; }
  static std::uint64_t front(std::uint64_t w) { return w & 0xffffffffu; }
  static std::uint64_t back(std::uint64_t w) { return w >> 32; }
  /// The next block from the front (owner) or the back (thief); false when none is left.
  bool claim(bool from_back, std::size_t& b) {
    std::uint64_t w = left.load(std::memory_order_relaxed);
    for (;;) {
      const std::uint64_t f = front(w), e = back(w);
      if (f >= e) return false;
      const std::uint64_t next = from_back ? pack(f, e - 1) : pack(f + 1, e);
      if (left.compare_exchange_weak(w, next, std::memory_order_acq_rel, std::memory_order_relaxed)) {
        b = static_cast<std::size_t>(from_back ? e - 1 : f);
        return true;
      }
    }
  }
};

/// The most threads a loop over blocks runs on (a loop asked for more runs on this many).
constexpr int kMaxRuns = 64;

}  // namespace detail

/// A loop over blocks (of rows of a pass over particles) on `threads` OpenMP threads when there
/// are two blocks or more. Each block writes its own output only, so which thread runs it never
/// changes a result. Each thread has its own run of consecutive blocks, the same in every pass,
/// so that a thread's particles stay in its core's caches from pass to pass and step to step
/// (blocks handed out dynamically moved between cores at every pass: on 2 threads a bed of 97 336
/// spheres ran 0.85x one thread, the gas 1.40x). A thread that has finished its run takes blocks
/// from the back of the run with the most left: a core slowed by other work (interrupts, another
/// process) then does not hold the others at the loop's end.
template <class F>
void parallel_for_blocks(std::size_t blocks, int threads, F&& body) {
  if (threads <= 1 || blocks < 2) {
    for (std::size_t b = 0; b < blocks; ++b) body(b);
    return;
  }
  const int nt = std::min(threads, detail::kMaxRuns);
  detail::BlockRun runs[detail::kMaxRuns];
  for (int t = 0; t < nt; ++t)
    runs[t].left.store(detail::BlockRun::pack(blocks * static_cast<std::size_t>(t) / static_cast<std::size_t>(nt),
                                              blocks * static_cast<std::size_t>(t + 1) / static_cast<std::size_t>(nt)),
                       std::memory_order_relaxed);
#pragma omp parallel num_threads(nt)
  {
    // (a run whose thread did not start is taken whole by the others)
    const int t = omp_get_thread_num();
    std::size_t b = 0;
    while (runs[t].claim(false, b)) body(b);
    for (;;) {
      int most = -1;
      std::uint64_t left = 0;
      for (int r = 0; r < nt; ++r) {
        const std::uint64_t w = runs[r].left.load(std::memory_order_relaxed);
        const std::uint64_t n =
            detail::BlockRun::back(w) - std::min(detail::BlockRun::back(w), detail::BlockRun::front(w));
        if (n > left) left = n, most = r;
      }
      if (most < 0) break;
      if (runs[most].claim(true, b)) body(b);
    }
  }
}

/// sum_i term(i) for i < n, exactly (core::ExactSum), then rounded: the same bits for every thread
/// count and every order of the terms.
template <class F>
double parallel_sum(std::size_t n, int threads, F&& term) {
  ExactSum total;
  if (threads <= 1 || n < kParallelMin) {
    for (std::size_t i = 0; i < n; ++i) total.add(term(i));
    return total.value();
  }
#pragma omp parallel num_threads(threads)
  {
    ExactSum part;
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) part.add(term(i));
#pragma omp critical(fracdem_parallel_sum)
    total += part;
  }
  return total.value();
}

/// Whether pred(i) holds for some i < n (every i asked: pred is cheap and has no branches), on
/// `threads` threads from kParallelMin on: the answer does not depend on the order.
template <class F>
bool parallel_any(std::size_t n, int threads, F&& pred) {
  int any = 0;
  if (threads <= 1 || n < kParallelMin) {
    for (std::size_t i = 0; i < n; ++i) any |= pred(i);
    return any != 0;
  }
#pragma omp parallel for schedule(static) num_threads(threads) reduction(| : any)
  for (std::size_t i = 0; i < n; ++i) any |= pred(i);
  return any != 0;
}

/// body(lo, hi) for `threads` consecutive ranges of [0, n), one per thread, when `work` (the
/// items each body goes through) is worth it, else body(0, n): for a serial list of updates
/// that each thread applies in the list's order to what lies in its range only (every element
/// then takes its updates in the same order, whatever the thread count).
template <class F>
void parallel_ranges(std::size_t n, std::size_t work, int threads, F&& body) {
  if (threads <= 1 || work < kParallelMin) {
    body(std::size_t{0}, n);
    return;
  }
#pragma omp parallel num_threads(threads)
  {
    const auto t = static_cast<std::size_t>(omp_get_thread_num()), nt = static_cast<std::size_t>(omp_get_num_threads());
    body(n * t / nt, n * (t + 1) / nt);
  }
}

}  // namespace fracdem::core
