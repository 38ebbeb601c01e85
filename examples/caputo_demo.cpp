// The fractional engine on a real case: the overlap history of a particle hitting a wall under the
// fractional law (docs/model.md, "The exact solution"), whose Caputo derivative is known in closed form:
//   delta(t)     = v0 t E_{2-a,2}(-lambda t^(2-a)),
//   D^a delta(t) = v0 t^(1-a) E_{2-a,2-a}(-lambda t^(2-a)),   lambda = c^a k^(1-a) / m.
// Each scheme differentiates the sampled history on a grid whose first interval is partial (the
// contact begins inside a step) and is compared with the closed form.
#include <fmt/core.h>

#include <cmath>
#include <numbers>

#include "fractional/caputo.hpp"
#include "fractional/mittag_leffler.hpp"

using namespace fracdem::fractional;

int main() {
  // the particle of the paper's Fig. 2 on its bottom plate: k, c from t_c = 1e-4 s, e = 0.9
  const double m = 1.35e-5, v0 = 0.21, tc = 1e-4, e = 0.9, a = 0.1;
  const double pi = std::numbers::pi, le = std::log(e);
  const double k = m * (pi * pi + le * le) / (tc * tc), c = -2.0 * m * le / tc;
  const double lambda = std::pow(c, a) * std::pow(k, 1.0 - a) / m;
  const double al = 2.0 - a;
  const auto delta = [&](double t) { return v0 * t * mittag_leffler(al, 2.0, -lambda * std::pow(t, al)); };
  const auto dadelta = [&](double t) {
    return v0 * std::pow(t, 1.0 - a) * mittag_leffler(al, 2.0 - a, -lambda * std::pow(t, al));
  };
  // contact duration: the first zero of delta after its maximum (bisection on the closed form)
  double lo = 0.5 * tc, hi = 3.0 * tc;
  for (int i = 0; i < 200 && hi - lo > 1e-16; ++i) (delta(0.5 * (lo + hi)) > 0 ? lo : hi) = 0.5 * (lo + hi);
  const double t_end = lo;

  fmt::print("fracdem caputo-demo: a particle (m = {} kg, v0 = {} m/s) on a wall, fractional law a = {}\n", m, v0, a);
  fmt::print("  k = {:.6g} N/m, c = {:.6g} N s/m; exact contact time {:.6e} s, restitution {:.6f}\n", k, c, t_end,
             -mittag_leffler(al, 1.0, -lambda * std::pow(t_end, al)));
  fmt::print("  D^a delta on the contact's grid (first interval 0.3 dt, the contact begins inside a step)\n\n");
  fmt::print("  {:>14} {:>10} {:>8} {:>16}\n", "scheme", "dt", "steps", "max rel. error");
  for (Scheme scheme : {Scheme::DirectL1, Scheme::DirectLinear, Scheme::Fast}) {
    for (double dt : {t_end / 50, t_end / 100, t_end / 200}) {
      const Caputo op(a, scheme, FastOptions{.step = dt});
      History hist;
      op.begin(hist, 0.0);
      double t = 0.0, h = 0.3 * dt, worst = 0.0, scale = 0.0;
      int steps = 0;
      while (t + h < t_end) {
        const double f = delta(t + h);
        const double got = op.evaluate(hist, h, f), want = dadelta(t + h);
        worst = std::max(worst, std::abs(got - want));
        scale = std::max(scale, std::abs(want));
        op.commit(hist, h, f);
        t += h;
        h = dt;
        ++steps;
      }
      fmt::print("  {:>14} {:>10.3e} {:>8} {:>16.3e}\n", to_string(scheme), dt, steps, worst / scale);
    }
  }
  fmt::print(
      "\n  error relative to max |D^a delta|; halving dt divides it by about 2^(2-a) (L1, fast) and 2^(3-a) "
      "(linear)\n");
  return 0;
}
