#pragma once
// The machinery one step shares between the integrators (MODEL.md sections 4-5):
//  1. the integrator moves every particle along a path over [t0, t0 + dt] (s = t - t0);
//  2. detect_events() locates on that path every contact begin, end and re-touch to the event
//     tolerance eps (the paper's Definitions 1-3, Algorithm 1);
//  3. event_quadrature() integrates each event contact's force over the part of the step it
//     really acted (Gauss-Legendre on the path), so the integrator's own samples of that force,
//     taken as if it acted over the whole step, can be replaced: event location matters for the
//     impulse as much as for the history's start;
//  4. end_forces() computes the forces at t0 + dt, applying the no-tension rule;
//  5. finish() commits the histories, confirms ended contacts and logs the events.
#include <vector>

#include "fracdem/model.hpp"
#include "fracdem/state.hpp"
#include "neighbor/pairs.hpp"
#include "simulation/forces.hpp"

namespace fracdem::detail {

/// Every particle's displacement from x0 and velocity inside the step.
struct Path {
  enum class Kind { Quadratic, Hermite } kind = Kind::Quadratic;
  double dt = 0.0;
  const std::vector<Vec3>* x0 = nullptr;
  const std::vector<Vec3>* v0 = nullptr;
  const std::vector<Vec3>* a0 = nullptr;  // Quadratic: x0 + s v0 + s^2/2 a0 (velocity Verlet's own path)
  const std::vector<Vec3>* x1 = nullptr;  // Hermite: the cubic through (x0, v0) and (x1, v1)
  const std::vector<Vec3>* v1 = nullptr;

  Vec3 displacement(std::size_t i, double s) const;
  Vec3 velocity(std::size_t i, double s) const;
};

/// Per contact, for the current step only.
struct StepInfo {
  double from = 0.0;     // s where its force starts acting in this step
  double to = 0.0;       // s where it stops
  double h0 = 0.0;       // s of its newest committed history sample (its begin, for a fresh one)
  bool active0 = false;  // touching at t0: the integrator sampled its force there
  bool fresh = false;    // began in this step
  bool event = false;    // acted over part of the step only
  bool remove = false;   // end confirmed: dropped when the step finishes
  Geometry end;          // geometry at t0 + dt
  double force1 = 0.0;   // P at t0 + dt
  // over [from, to], by quadrature (event contacts) or from the integrator's samples
  Vec3 impulse;            // int P e dt: the impulse on the partner, N s
  Vec3 moment;             // int (dt - s) P e dt, N s^2 (its effect on the end position)
  double work = 0.0;       // int P d(overlap), J
  double wall_work = 0.0;  // int P n.u dt for a moving wall (external work), J
};

/// RK4's samples of one contact's force at its four stages.
struct StageRecord {
  Vec3 force[4];                                          // P e
  double work[4] = {0, 0, 0, 0}, wall[4] = {0, 0, 0, 0};  // P rate, P n.u
};

struct Cache {
  neighbor::VerletList list;
  std::vector<neighbor::Pair> pairs;
  std::vector<StepInfo> info;
  std::vector<StageRecord> stages;  // RK4 only
  std::vector<Vec3> x0, v0, a0, x1, v1, vh, f1, fe0, fe1;
  std::vector<std::uint8_t> flags, cut;  // scratch flags (per candidate pair, particle) and per contact
};

/// Geometry of contact c on the path at s.
Geometry path_geometry(const Model& m, const Path& p, double t0, const Contact& c, double s);
/// Geometry of contact c at positions x, velocities v, time t.
Geometry state_geometry(const Model& m, const std::vector<Vec3>& x, const std::vector<Vec3>& v, double t,
                        const Contact& c);

/// Start a step: one StepInfo per contact alive at t0.
void begin_step(const Model& m, const State& st, Cache& cache);
/// Replace the integrator's own samples of each event contact's force by its quadrature:
/// positions (own_moment, on the partner) and velocities (own_impulse), as the integrator says.
void apply_correction(const Model& m, const Contact& c, const Vec3& d_moment, const Vec3& d_impulse, Cache& cache);
void detect_events(const Model& m, State& st, Cache& cache, const Path& p);
/// Quadrature of every event contact's force over [from, to].
void event_quadrature(const Model& m, const State& st, Cache& cache, const Path& p);
/// Forces at t0 + dt into cache.f1 (external included) from positions x and rate velocities v;
/// fills info.end and info.force1; returns the contacts that the no-tension rule released.
std::vector<std::int32_t> end_forces(const Model& m, State& st, Cache& cache, const Path& p, const std::vector<Vec3>& x,
                                     const std::vector<Vec3>& v);
/// Commit histories and law state at t0 + dt, confirm ends, log events, check stability,
/// and install x, v, f as the new state.
void finish(const Model& m, State& st, Cache& cache);

/// Illinois (modified regula falsi) root of g on [a, b] with g(a) g(b) <= 0, to |g| <= tol.
template <class G>
double locate_root(G&& g, double a, double b, double ga, double gb, double tol) {
  if (std::abs(ga) <= tol) return a;
  if (std::abs(gb) <= tol) return b;
  int side = 0;
  for (int it = 0; it < 200 && b - a > 1e-15 * std::max(std::abs(a), std::abs(b)); ++it) {
    const double s = (a * gb - b * ga) / (gb - ga);
    const double gs = g(s);
    if (std::abs(gs) <= tol) return s;
    if ((gs > 0) == (gb > 0)) {
      b = s, gb = gs;
      if (side == -1) ga *= 0.5;
      side = -1;
    } else {
      a = s, ga = gs;
      if (side == 1) gb *= 0.5;
      side = 1;
    }
  }
  return 0.5 * (a + b);
}

}  // namespace fracdem::detail
