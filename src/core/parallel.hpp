#pragma once
// Loops over particles or contacts whose iterations write disjoint data: run on `threads` OpenMP
// threads when asked and worth it, as a plain loop otherwise (no runtime call at all). Anything
// whose order matters (sums, table edits) stays outside, in a fixed order: results are the same
// bits for every thread count.
#include <omp.h>

#include <algorithm>
#include <cstddef>
#include <vector>

#include "core/exact_sum.hpp"

namespace fracdem::core {

/// Below this many iterations one thread does the work: a parallel region costs microseconds.
constexpr std::size_t kParallelMin = 256;

template <class F>
void parallel_for(std::size_t n, int threads, F&& body) {
  if (threads <= 1 || n < kParallelMin) {
    for (std::size_t i = 0; i < n; ++i) body(i);
    return;
  }
#pragma omp parallel for schedule(static) num_threads(threads)
  for (std::size_t i = 0; i < n; ++i) body(i);
}

/// A loop over blocks (of rows of a pass over particles) on `threads` OpenMP threads when there
/// are two blocks or more. Each block writes its own output only. Scheduled statically: every
/// pass over the same blocks gives each thread the same run of them, so a thread's particles stay
/// in its core's caches from pass to pass and step to step. (Blocks handed out dynamically moved
/// between cores at every pass: on 2 threads a bed of 97 336 spheres ran 0.85x one thread, 1.64x
/// now; the gas 1.40x, now 1.66x.)
template <class F>
void parallel_for_blocks(std::size_t blocks, int threads, F&& body) {
  if (threads <= 1 || blocks < 2) {
    for (std::size_t b = 0; b < blocks; ++b) body(b);
    return;
  }
#pragma omp parallel for schedule(static) num_threads(threads)
  for (std::size_t b = 0; b < blocks; ++b) body(b);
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
