// Sum-of-exponentials kernel: the trapezoidal rule in x = log s applied to
//   t^(-a) = 1/Gamma(a) * int_{-inf}^{inf} exp(a x - e^x t) dx,
// whose integrand is analytic in |Im x| < pi/2, so the rule converges like exp(-pi^2/h).
// The nodes below x_lo have s_j t << 1 for every t <= T and are lumped into the constant w_c
// (their exact geometric sum); the nodes above x_hi have decayed below the tolerance at t = delta.
// Step h and both cut-offs come from error estimates and are then verified on a dense grid.
#include "fractional/soe_kernel.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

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
  const double ymax = std::log(H);
  const double dy = h / 16.0;
  for (double y = 0.0;; y += dy) {
    y = std::min(y, ymax);
    const double tau = std::exp(y);
    double approx = b.wc;
    for (std::size_t j = 0; j < n; ++j) approx += b.w[j] * std::exp(-std::exp(b.xi[j]) * tau);
    const double exact = std::pow(tau, -a);
    b.max_rel_err = std::max(b.max_rel_err, std::abs(approx - exact) / exact);
    if (y >= ymax) break;
  }
  return b;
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
