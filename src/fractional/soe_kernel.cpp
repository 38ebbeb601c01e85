// Sum-of-exponentials kernel: the trapezoidal rule in x = log s applied to
//   t^(-a) = 1/Gamma(a) * int_{-inf}^{inf} exp(a x - e^x t) dx,
// whose integrand is analytic in |Im x| < pi/2, so the rule converges like exp(-pi^2/h).
// The nodes below x_lo have s_j t << 1 for every t <= T and are lumped into the constant w_c
// (their exact geometric sum); the nodes above x_hi have decayed below the tolerance at t = delta.
// Step h and both cut-offs come from error estimates and are then verified on a dense grid.
// The slowest nodes and the constant are then replaced by a few Gauss nodes (reduce(), below).
#include "fractional/soe_kernel.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "fractional/gauss_rule.hpp"
#include "fractional/mittag_leffler.hpp"

namespace fracdem::fractional {
namespace {

constexpr std::size_t kMaxNodes = 512;

// x / expm1(x), continuous at x = 0
double x_over_expm1(double x) { return x == 0.0 ? 1.0 : x / std::expm1(x); }

struct Build {
  std::vector<double> xi, w;  // log(s delta) and weights in units of delta^(-a)
  double wc = 0.0, max_rel_err = 0.0;
};

// The check grid: tau = t / delta in [1, H], 16 points per period (h) of the trapezoidal error in log tau.
std::vector<double> check_points(double H, double h) {
  std::vector<double> out;
  const double ymax = std::log(H), dy = h / 16.0;
  for (double y = 0.0;; y += dy) {
    y = std::min(y, ymax);
    out.push_back(std::exp(y));
    if (y >= ymax) break;
  }
  return out;
}

// The largest relative error of b against tau^(-a) at the points taus (exact: their tau^(-a)).
double max_error(const Build& b, const std::vector<double>& taus, const std::vector<double>& exact) {
  double err = 0.0;
  for (std::size_t p = 0; p < taus.size(); ++p) {
    double approx = b.wc;
    for (std::size_t j = 0; j < b.xi.size(); ++j) approx += b.w[j] * std::exp(-std::exp(b.xi[j]) * taus[p]);
    err = std::max(err, std::abs(approx - exact[p]) / exact[p]);
  }
  return err;
}

// tau^(-a) at each of taus
std::vector<double> powers(const std::vector<double>& taus, double a) {
  std::vector<double> out;
  for (const double tau : taus) out.push_back(std::pow(tau, -a));
  return out;
}

// Everything in units of delta: tau = t / delta in [1, H].
Build build(double a, double eps, double H, double h) {
  Build b;
  // upper cut-off: Gamma(a, u)/Gamma(a) <= u^(a-1) e^(-u)/Gamma(a) <= eps/4 at tau = 1
  const double rg = rgamma(a);
  double u = std::max(1.0, std::log(4.0 / eps));
  if (rg > 0.0)
    for (int i = 0; i < 30; ++i) u = std::max(1.0, std::log(4.0 * rg / eps) + (a - 1.0) * std::log(u));
  const double xi_hi = std::log(u);
  // lower cut-off: the lumped nodes' error t * sum_{j<0} w_j s_j, relative to t^(-a), <= eps/4 at T
  const double g1 = std::tgamma(1.0 + a);
  double xi_lo =
      (std::log(eps / 4.0) + std::log(g1) + std::log(std::expm1((1.0 + a) * h)) - std::log(h * a)) / (1.0 + a) -
      std::log(H);
  xi_lo = std::min(xi_lo, xi_hi);  // a = 0: the constant alone is exact
  const auto n = static_cast<std::size_t>(std::ceil((xi_hi - xi_lo) / h - 1e-9)) + (xi_lo < xi_hi ? 1 : 0);
  if (n > kMaxNodes) throw std::invalid_argument("SoeKernel: tolerance and horizon need too many exponentials");
  for (std::size_t j = 0; j < n; ++j) {
    const double x = xi_lo + h * static_cast<double>(j);
    b.xi.push_back(x);
    b.w.push_back(h * a * std::exp(a * x) / g1);
  }
  b.wc = x_over_expm1(a * h) * std::exp(a * xi_lo) / g1;
  // verify on a grid 16 points per period of the trapezoidal error in log t
  const std::vector<double> taus = check_points(H, h);
  b.max_rel_err = max_error(b, taus, powers(taus, a));
  return b;
}

// The nodes with s <= sigma / H (s tau <= sigma over the whole horizon) and the constant form a
// measure on [0, sigma / H] whose exponentials are smooth functions of s there: its Gauss rule of
// n points integrates each exp(-s tau) to about (sigma / 4)^(2n) / (2n)! of the measure's mass, so
// a few nodes replace the slowest ones and the constant (Beylkin & Monzon, ACHA 28, 2010, reduce
// the same range by a Prony-type method). A rule is kept only where it changes the kernel by at
// most kReducedShare eps of t^(-a) on the check grid and the whole stays within eps; of the sigmas
// tried, the one with the fewest nodes in all. Then the fastest nodes go while the whole stays
// within eps (the upper cut-off's estimate is one node generous).
constexpr double kReducedShare = 0.25;
Build reduce(const Build& full, double a, double eps, double H, double h) {
  const std::vector<double> taus = check_points(H, h), exact = powers(taus, a);
  std::vector<double> approx(taus.size());
  for (std::size_t p = 0; p < taus.size(); ++p) {
    approx[p] = full.wc;
    for (std::size_t j = 0; j < full.xi.size(); ++j) approx[p] += full.w[j] * std::exp(-std::exp(full.xi[j]) * taus[p]);
  }
  Build best = full;
  for (const double sigma : {0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 32.0}) {
    const double S = sigma / H;  // (in units of 1/delta)
    std::vector<double> points, mass;
    if (full.wc > 0.0) points.push_back(0.0), mass.push_back(full.wc);
    std::size_t slow = 0;  // the nodes replaced: full.xi[0 .. slow)
    for (; slow < full.xi.size() && std::exp(full.xi[slow]) <= S; ++slow)
      points.push_back(std::exp(full.xi[slow]) / S), mass.push_back(full.w[slow]);
    for (std::size_t n = 1; n < points.size() && n + full.xi.size() - slow < best.xi.size(); ++n) {
      const GaussRule rule = gauss_rule(points, mass, n);
      double change = 0.0, err = 0.0;
      for (std::size_t p = 0; p < taus.size() && change <= kReducedShare * eps && err <= eps; ++p) {
        double d = 0.0;
        for (std::size_t i = 0; i < points.size(); ++i) d -= mass[i] * std::exp(-points[i] * S * taus[p]);
        for (std::size_t k = 0; k < n; ++k) d += rule.weights[k] * std::exp(-rule.nodes[k] * S * taus[p]);
        change = std::max(change, std::abs(d) / exact[p]);
        err = std::max(err, std::abs(approx[p] + d - exact[p]) / exact[p]);
      }
      if (change > kReducedShare * eps || err > eps) continue;
      Build b;
      for (std::size_t k = 0; k < n; ++k) b.xi.push_back(std::log(rule.nodes[k] * S)), b.w.push_back(rule.weights[k]);
      b.xi.insert(b.xi.end(), full.xi.begin() + static_cast<std::ptrdiff_t>(slow), full.xi.end());
      b.w.insert(b.w.end(), full.w.begin() + static_cast<std::ptrdiff_t>(slow), full.w.end());
      best = b;
      break;
    }
  }
  best.max_rel_err = max_error(best, taus, exact);  // (as evaluate() sums it)
  while (best.xi.size() > 1) {
    Build fewer = best;
    fewer.xi.pop_back(), fewer.w.pop_back();
    fewer.max_rel_err = max_error(fewer, taus, exact);
    if (fewer.max_rel_err > eps) break;
    best = fewer;
  }
  return best;
}

}  // namespace

SoeKernel::SoeKernel(double alpha, double step, double tolerance, double horizon_steps)
    : alpha_(alpha), step_(step), tolerance_(tolerance), horizon_(horizon_steps) {
  if (!(alpha >= 0.0 && alpha <= 1.0)) throw std::invalid_argument("SoeKernel: alpha must be in [0, 1]");
  if (!(step > 0.0 && std::isfinite(step))) throw std::invalid_argument("SoeKernel: step must be positive");
  if (!(tolerance >= 1e-13 && tolerance <= 1e-3))
    throw std::invalid_argument("SoeKernel: tolerance must be in [1e-13, 1e-3]");
  if (!(horizon_steps >= 2.0 && horizon_steps <= 1e15))
    throw std::invalid_argument("SoeKernel: horizon must be in [2, 1e15] steps");

  // step from the Poisson-summation estimate, refined until the measured error meets the target
  double h = std::numbers::pi * std::numbers::pi / std::log(8.0 / tolerance);
  Build b;
  for (int attempt = 0;; ++attempt) {
    b = build(alpha, tolerance, horizon_steps, h);
    if (b.max_rel_err <= tolerance) break;
    if (attempt == 40) throw std::runtime_error("SoeKernel: could not reach the tolerance");
    h *= 0.93;
  }
  if (alpha > 0.0) b = reduce(b, alpha, tolerance, horizon_steps, h);
  max_rel_err_ = b.max_rel_err;
  const double p = 1.0 - alpha;
  weights_1_[0] = std::pow(step, p);
  weights_1_[1] = std::pow(step, p) * std::expm1(p * std::log1p(1.0));
  weights_half_[0] = std::pow(0.5 * step, p);
  weights_half_[1] = std::pow(0.5 * step, p) * std::expm1(p * std::log1p(2.0));
  const double scale = std::pow(step, -alpha);
  wc_ = b.wc * scale;
  for (std::size_t j = 0; j < b.xi.size(); ++j) {
    const double sd = std::exp(b.xi[j]);  // s_j * step
    s_.push_back(sd / step);
    w_.push_back(b.w[j] * scale);
    decay_1_.push_back(std::exp(-sd));
    gain_1_.push_back(w_.back() * (-std::expm1(-sd)) / sd);
    decay_2_.push_back(std::exp(-2.0 * sd));
    decay_15_.push_back(std::exp(-1.5 * sd));
  }
  for (auto* t : {&decay_1_, &gain_1_, &decay_2_, &decay_15_}) t->resize(padded_size(), 0.0);
}

double SoeKernel::evaluate(double t) const {
  double sum = wc_;
  for (std::size_t j = 0; j < s_.size(); ++j) sum += w_[j] * std::exp(-s_[j] * t);
  return sum;
}

const double* SoeKernel::decay_table(double window, double trial) const {
  if (window != step_) return nullptr;
  if (trial == step_) return decay_2_.data();
  if (trial == 0.5 * step_) return decay_15_.data();
  return nullptr;
}

const double* SoeKernel::window_weights(double window, double trial) const {
  if (window != step_) return nullptr;
  if (trial == step_) return weights_1_;
  if (trial == 0.5 * step_) return weights_half_;
  return nullptr;
}

}  // namespace fracdem::fractional
