// Cost of one evaluate + commit of a contact's Caputo history, against the contact's length m.
// The history is prefilled to m intervals; it grows during timing and is restored from the
// prefilled copy once it passes m + max(16, m/8), so each figure is for lengths in that range and
// includes the restore's copy, amortized (at most a few ns).
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "fractional/caputo.hpp"

using namespace fracdem::fractional;

namespace {

constexpr double kStep = 1e-6;

double sample(std::int64_t i) { return std::sin(1e-3 * static_cast<double>(i)) + 1e-4 * static_cast<double>(i); }

void run(benchmark::State& state, const Caputo& op) {
  const std::int64_t m = state.range(0);
  History prefilled;
  op.begin(prefilled, 0.0);
  op.commit(prefilled, 0.37 * kStep, sample(0));
  for (std::int64_t i = 1; i < m; ++i) op.commit(prefilled, kStep, sample(i));
  const std::int64_t limit = m + std::max<std::int64_t>(16, m / 8);
  History hist = prefilled;
  std::int64_t i = m;
  for (auto _ : state) {
    const double f = sample(i++);
    benchmark::DoNotOptimize(op.evaluate(hist, kStep, f));
    op.commit(hist, kStep, f);
    if (hist.intervals() >= limit) {
      hist = prefilled;
      i = m;
    }
  }
  state.counters["bytes"] = static_cast<double>(Caputo::bytes(prefilled));
  state.counters["nodes"] = op.kernel() ? static_cast<double>(op.kernel()->size()) : 0.0;
}

void BM_DirectL1(benchmark::State& state) { run(state, Caputo(0.5, Scheme::DirectL1)); }
void BM_DirectLinear(benchmark::State& state) { run(state, Caputo(0.5, Scheme::DirectLinear)); }
void BM_Fast(benchmark::State& state) { run(state, Caputo(0.5, Scheme::Fast, FastOptions{.step = kStep})); }

// The engine's young contacts: eq. 8 with tabulated weights in a contiguous slot (what a contact
// costs while it is at most switch_after() intervals old: 8 by default, a window of 64 here so
// that the cost's growth with the length shows), against the same lengths summed with computed
// weights (BM_DirectL1) and compressed (BM_FastCompressed).
void BM_FastYoung(benchmark::State& state) {
  const std::int64_t m = state.range(0);
  const Caputo op(0.5, Scheme::Fast, FastOptions{.step = kStep, .switch_after = 64});
  std::vector<double> prefilled(op.young_stride());
  op.young_begin(prefilled.data(), 0.0);
  op.young_commit(prefilled.data(), 0.37 * kStep, sample(0));
  for (std::int64_t i = 1; i < m; ++i) op.young_commit(prefilled.data(), kStep, sample(i));
  std::vector<double> y = prefilled;
  std::int64_t i = m;
  for (auto _ : state) {
    const double f = sample(i++);
    benchmark::DoNotOptimize(op.young_evaluate(y.data(), kStep, f));
    if (!op.young_commit(y.data(), kStep, f) || i >= m + 8) {
      y = prefilled;
      i = m;
    }
  }
  state.counters["bytes"] = static_cast<double>(sizeof(double) * op.young_stride());
}

// The engine's old contacts: compressed histories in contiguous slots of the pool, visited in
// order as the engine's passes visit them; range = slots in the pool (1: the slot stays in cache;
// 10^4 and more: the pool streams from memory). Per slot: one evaluate at a whole step (the
// tail the last commit formed) and one commit (fold, next tail).
void BM_FastOld(benchmark::State& state) {
  const auto slots = static_cast<std::size_t>(state.range(0));
  const Caputo op(0.5, Scheme::Fast, FastOptions{.step = kStep});
  History hist;
  op.begin(hist, 0.0);
  op.commit(hist, 0.37 * kStep, sample(0));
  std::int64_t i = 1;
  while (!op.packable(hist)) op.commit(hist, kStep, sample(i++));
  const std::size_t stride = op.old_states(), head = Caputo::kOldHead;
  std::vector<double> pool(slots * stride), heads(slots * head);  // (as the contact table keeps them)
  for (std::size_t q = 0; q < slots; ++q) op.old_pack(hist, heads.data() + q * head, pool.data() + q * stride);
  std::size_t q = 0;
  for (auto _ : state) {
    double *y = heads.data() + q * head, *v = pool.data() + q * stride;
    const double f = sample(i++);
    benchmark::DoNotOptimize(op.old_evaluate(y, v, kStep, f));
    op.old_commit(y, v, kStep, f);
    if (++q == slots) q = 0;
  }
  state.counters["bytes"] = static_cast<double>(sizeof(double) * (stride + head));
  state.counters["nodes"] = static_cast<double>(op.kernel()->size());
}

// The switch point: the fast scheme held in its direct phase, or compressed from the start.
void BM_FastDirectPhase(benchmark::State& state) {
  run(state, Caputo(0.5, Scheme::Fast, FastOptions{.step = kStep, .switch_after = std::int64_t{1} << 40}));
}
void BM_FastCompressed(benchmark::State& state) {
  run(state, Caputo(0.5, Scheme::Fast, FastOptions{.step = kStep, .switch_after = 0}));
}

void BM_KernelBuild(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(SoeKernel(0.5, kStep, 1e-9, 1e9));
}

}  // namespace

BENCHMARK(BM_DirectL1)->RangeMultiplier(10)->Range(10, 1'000'000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DirectLinear)->RangeMultiplier(10)->Range(10, 1'000'000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Fast)->RangeMultiplier(10)->Range(10, 1'000'000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FastYoung)->RangeMultiplier(2)->Range(4, 56)->Unit(benchmark::kNanosecond);
BENCHMARK(BM_FastOld)->RangeMultiplier(100)->Range(1, 100'000)->Unit(benchmark::kNanosecond);
BENCHMARK(BM_FastDirectPhase)->RangeMultiplier(2)->Range(4, 128)->Unit(benchmark::kNanosecond);
BENCHMARK(BM_FastCompressed)->RangeMultiplier(2)->Range(4, 128)->Unit(benchmark::kNanosecond);
BENCHMARK(BM_KernelBuild)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
