// The engine: accuracy per unit cost of the two integrators on the exact one-particle case (the
// measurement behind the default integrator, docs/model.md), and a 2-D box of 500 cohesive
// particles whose time per step must stay flat as its contacts grow old, and the event-driven
// integrator's cost per collision in a 3-D hard-sphere gas, dilute and dense.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <numbers>
#include <random>

#include "fracdem/simulation.hpp"
#include "fractional/mittag_leffler.hpp"

using namespace fracdem;

namespace {

constexpr double kMass = 1.35e-5, kRadius = 1.4e-3, kSpeed = 0.21, kTc = 1e-4, kE = 0.9;

// args: integrator (0 Verlet, 1 RK4), 100 a, step divisions of t_c
void BM_WallImpactAccuracy(benchmark::State& state) {
  const auto integ = state.range(0) == 0 ? IntegratorKind::Verlet : IntegratorKind::RK4;
  const double a = static_cast<double>(state.range(1)) / 100.0, dt = kTc / static_cast<double>(state.range(2));
  const double pi = std::numbers::pi, le = std::log(kE);
  const double k = kMass * (pi * pi + le * le) / (kTc * kTc), c = -2.0 * kMass * le / kTc;
  const double lambda = std::pow(c, a) * std::pow(k, 1.0 - a) / kMass;
  Spec s;
  s.dimension = 1;
  s.step = dt;
  s.integrator = integ;
  s.contact.kind = laws::Kind::Fractional;
  s.contact.alpha = a;
  s.contact.stiffness = k;
  s.contact.damping = c;
  s.walls.push_back({"plate", {0, 0, 0}, {1, 0, 0}, std::nullopt});
  const double gap = kSpeed * dt * 10.37;
  s.particles.push_back({kRadius, kMass, "grain", {kRadius + gap, 0, 0}, {-kSpeed, 0, 0}, {}, std::nullopt});
  const Compiled comp = compile(s);
  std::vector<std::pair<double, double>> samples;  // (time, overlap), analysed after timing
  samples.reserve(1 << 16);
  std::int64_t steps = 0;
  for (auto _ : state) {
    State st = comp.state;
    samples.clear();
    bool ended = false;
    while (!ended) {
      step(comp.model, st);
      ++steps;
      for (const auto& ev : st.events) ended |= ev.type == ContactEvent::Type::End;
      st.events.clear();
      samples.emplace_back(st.time, kRadius - st.position(0).x);
    }
  }
  double worst = 0, peak = 0;
  for (const auto& [t, overlap] : samples) {
    const double tau = t - gap / kSpeed;
    if (tau <= 0) continue;
    const double ex = kSpeed * tau * fractional::mittag_leffler(2.0 - a, 2.0, -lambda * std::pow(tau, 2.0 - a));
    if (ex <= 0) continue;
    worst = std::max(worst, std::abs(overlap - ex));
    peak = std::max(peak, ex);
  }
  state.counters["overlap_error"] = worst / peak;
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
}

// 500 particles in a 2-D box with walls, a = 0.7: clusters form and their contacts last; the
// fast history keeps the cost per step independent of their age. Reports the time per step
// and per contact-step in the first and last tenth of the run. args: steps, the overlap's form
// (0 normal, 1 vector: a history per component of zeta).
void BM_CohesiveBox2D(benchmark::State& state) {
  const std::int64_t total = state.range(0);
  Spec s;
  s.dimension = 2;
  s.step = 2e-6;
  s.contact.kind = laws::Kind::Fractional;
  s.contact.alpha = 0.7;
  s.contact.contact_time = 1e-4;
  s.contact.restitution = 0.9;
  s.contact.overlap = state.range(1) ? Overlap::Vector : Overlap::Normal;
  const double L = 0.1;
  s.walls = {{"bottom", {0, 0, 0}, {0, 1, 0}, std::nullopt},
             {"top", {0, L, 0}, {0, -1, 0}, std::nullopt},
             {"left", {0, 0, 0}, {1, 0, 0}, std::nullopt},
             {"right", {L, 0, 0}, {-1, 0, 0}, std::nullopt}};
  s.domain = DomainSpec{{0, 0, 0}, {L, L, 0}, {false, false, false}};
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  for (int i = 0; i < 25; ++i)
    for (int j = 0; j < 20; ++j)
      s.particles.push_back({kRadius,
                             kMass,
                             "grain",
                             {0.004 + 0.0038 * i, 0.004 + 0.0046 * j, 0},
                             {u(rng), u(rng), 0},
                             {},
                             std::nullopt});
  const Compiled comp = compile(s);
  if (!comp.ok()) {
    state.SkipWithError(comp.problems[0].what.c_str());
    return;
  }
  for (auto _ : state) {
    State st = comp.state;
    const std::int64_t window = total / 10;
    const double wsteps = static_cast<double>(window);
    double first = 0, last = 0, first_c = 0, last_c = 0;
    for (int w = 0; w < 10; ++w) {
      double contact_steps = 0;
      const auto t0 = std::chrono::steady_clock::now();
      for (std::int64_t n = 0; n < window; ++n) {
        step(comp.model, st);
        contact_steps += static_cast<double>(st.contacts.size());
        st.events.clear();
      }
      const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (w == 0) first = secs / wsteps, first_c = secs / contact_steps;
      if (w == 9) last = secs / wsteps, last_c = secs / contact_steps;
      if (w == 9) state.counters["contacts_end"] = static_cast<double>(st.contacts.size());
      if (w == 0) state.counters["contacts_first"] = contact_steps / wsteps;
    }
    state.counters["us_per_step_first"] = first * 1e6;
    state.counters["us_per_step_last"] = last * 1e6;
    state.counters["ns_per_contact_step_first"] = first_c * 1e9;
    state.counters["ns_per_contact_step_last"] = last_c * 1e9;
    state.counters["clusters_end"] = static_cast<double>(diagnostics(comp.model, st).clusters);
  }
}

// args: particles, 100 x packing fraction. A periodic cube of hard spheres at e = 0.9 (the TC rule
// at 1e-4 s), Maxwellian speeds of 1 m/s per axis; one step is about one collision per particle.
void BM_HardSphereGas(benchmark::State& state) {
  const auto n = static_cast<int>(state.range(0));
  const double phi = 0.01 * static_cast<double>(state.range(1)), r = 1e-3;
  const double L = std::cbrt(n * 4.0 / 3.0 * std::numbers::pi * r * r * r / phi);
  const int side = static_cast<int>(std::ceil(std::cbrt(n)));
  // a collision per particle takes about a mean free time, 1 / (4 n sigma^2 chi sqrt(pi T / m))
  const double density = n / (L * L * L), chi = (1 - phi / 2) / std::pow(1 - phi, 3);
  Spec s;
  s.dimension = 3;
  s.step = 1.0 / (4 * density * 4 * r * r * chi * std::sqrt(std::numbers::pi));
  s.integrator = IntegratorKind::EventDriven;
  s.contact.kind = laws::Kind::SpringDashpot;
  s.contact.contact_time = 1e-4;
  s.contact.restitution = 0.9;
  s.domain = DomainSpec{{0, 0, 0}, {L, L, L}, {true, true, true}};
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int k = 0; k < n; ++k)
    s.particles.push_back(
        {r,
         1e-5,
         "a",
         {(k % side + 0.5) * L / side, (k / side % side + 0.5) * L / side, (k / side / side + 0.5) * L / side},
         {g(rng), g(rng), g(rng)},
         {},
         std::nullopt});
  const Compiled comp = compile(s);
  if (!comp.ok()) {
    state.SkipWithError(comp.problems[0].what.c_str());
    return;
  }
  State st = comp.state;
  for (int k = 0; k < 3; ++k) step(comp.model, st), st.events.clear();  // forget the lattice
  const std::int64_t before = st.contacts_ended;
  for (auto _ : state) {
    step(comp.model, st);
    st.events.clear();
  }
  state.counters["collisions_per_s"] =
      benchmark::Counter(static_cast<double>(st.contacts_ended - before), benchmark::Counter::kIsRate);
  state.counters["collisions_per_particle_step"] =
      static_cast<double>(st.contacts_ended - before) / n / static_cast<double>(state.iterations());
}

}  // namespace

BENCHMARK(BM_WallImpactAccuracy)
    ->ArgsProduct({{0, 1}, {0, 10, 35}, {25, 50, 100, 200, 400}})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CohesiveBox2D)
    ->ArgsProduct({{100'000, 1'000'000}, {0, 1}})
    ->ArgNames({"steps", "vector"})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);
BENCHMARK(BM_HardSphereGas)->ArgsProduct({{4096, 32768}, {5, 30}})->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
