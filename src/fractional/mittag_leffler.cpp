// Mittag-Leffler function by numerical inversion of its Laplace transform on an optimal parabolic
// contour (OPC): R. Garrappa, "Numerical evaluation of two and three parameter Mittag-Leffler
// functions", SIAM J. Numer. Anal. 53(3) (2015) 1350-1369, with the contour parameters of
// Weideman & Trefethen, "Parabolic and hyperbolic contours for computing the Bromwich integral",
// Math. Comp. 76 (2007). Small arguments use the power series, which is exact there.
//
//   E_{a,b}(z) = 1/(2 pi i) int_C e^s s^(a-b) / (s^a - z) ds + sum of residues right of C,
//   residue at a pole s* (s*^a = z):  s*^(1-b) e^{s*} / a.
#include "fractional/mittag_leffler.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace fracdem::fractional {
namespace {

using cplx = std::complex<double>;
constexpr double kPi = std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();
const double kLogEps = std::log(std::numeric_limits<double>::epsilon());
// Below this |z| the series has no cancellation to speak of (its terms fall from the first).
constexpr double kSeriesLimit = 1.0;

struct ContourParams {
  double mu = 0, h = 0, n = kInf;  // parabola s(u) = mu (1 + i u)^2, step h, nodes -n..n
};

// Optimal parabola in a region bounded on the right by a singularity (Garrappa's Sec. 3, "RB").
ContourParams region_bounded(double phi_j, double phi_j1, double pj, double qj, double log_epsilon) {
  constexpr double fac = 1.01;
  const double f_max = std::exp(log_epsilon - kLogEps);
  const double sq_j = std::sqrt(phi_j);
  const double threshold = 2.0 * std::sqrt(log_epsilon - kLogEps);
  const double sq_j1 = std::min(std::sqrt(phi_j1), threshold - sq_j);
  double sqbar_j = sq_j, sqbar_j1 = sq_j1, f_bar = 1.0;
  const bool p_zero = pj < 1e-14, q_zero = qj < 1e-14;
  if (p_zero && q_zero) {
    // both strengths vanish: the region is usable as it is
  } else if (p_zero) {
    const double f_min = sq_j > 0 ? fac * std::pow(sq_j / (sq_j1 - sq_j), qj) : fac;
    if (f_min >= f_max) return {};
    f_bar = f_min + f_min / f_max * (f_max - f_min);
    const double fq = std::pow(f_bar, -1.0 / qj);
    sqbar_j1 = (2.0 * sq_j1 - fq * sq_j) / (2.0 + fq);
  } else if (q_zero) {
    const double f_min = fac * std::pow(sq_j1 / (sq_j1 - sq_j), pj);
    if (f_min >= f_max) return {};
    f_bar = f_min + f_min / f_max * (f_max - f_min);
    const double fp = std::pow(f_bar, -1.0 / pj);
    sqbar_j = (2.0 * sq_j + fp * sq_j1) / (2.0 - fp);
  } else {
    double f_min = fac * (sq_j + sq_j1) / std::pow(sq_j1 - sq_j, std::max(pj, qj));
    if (f_min >= f_max) return {};
    f_min = std::max(f_min, 1.5);
    f_bar = f_min + f_min / f_max * (f_max - f_min);
    const double fp = std::pow(f_bar, -1.0 / pj), fq = std::pow(f_bar, -1.0 / qj);
    const double w = -phi_j1 / log_epsilon;
    const double den = 2.0 + w - (1.0 + w) * fp + fq;
    sqbar_j = ((2.0 + w + fq) * sq_j + fp * sq_j1) / den;
    sqbar_j1 = (-(1.0 + w) * fq * sq_j + (2.0 + w - (1.0 + w) * fp) * sq_j1) / den;
  }
  const double log_eps_bar = log_epsilon - std::log(f_bar);
  const double w = -sqbar_j1 * sqbar_j1 / log_eps_bar;
  ContourParams c;
  c.mu = std::pow(((1.0 + w) * sqbar_j + sqbar_j1) / (2.0 + w), 2);
  c.h = -2.0 * kPi / log_eps_bar * (sqbar_j1 - sqbar_j) / ((1.0 + w) * sqbar_j + sqbar_j1);
  c.n = std::ceil(std::sqrt(1.0 - log_eps_bar / c.mu) / c.h);
  return c;
}

// Optimal parabola in the region right of the last singularity (Garrappa's Sec. 3, "RU").
ContourParams region_unbounded(double phi_j, double pj, double log_epsilon) {
  const double sq_j = std::sqrt(phi_j);
  double phibar = phi_j > 0 ? phi_j * 1.01 : 0.01;
  double sqbar = std::sqrt(phibar);
  constexpr double f_min = 1, f_max = 10, f_tar = 5;
  double n = 0, a = 0, sq_mu = 0;
  for (int iter = 0; iter < 100; ++iter) {
    const double phi_t = phibar;
    const double le = log_epsilon / phi_t;
    n = std::ceil(phi_t / kPi * (1.0 - 1.5 * le + std::sqrt(1.0 - 2.0 * le)));
    a = kPi * n / phi_t;
    sq_mu = sqbar * std::abs(4.0 - a) / std::abs(7.0 - std::sqrt(1.0 + 12.0 * a));
    const double fbar = std::pow((sqbar - sq_j) / sq_mu, -pj);
    if (pj < 1e-14 || (f_min < fbar && fbar < f_max)) break;
    sqbar = std::pow(f_tar, -1.0 / pj) * sq_mu + sq_j;
    phibar = sqbar * sqbar;
  }
  ContourParams c;
  c.mu = sq_mu * sq_mu;
  c.n = n;
  c.h = (-3.0 * a - 2.0 + 2.0 * std::sqrt(1.0 + 12.0 * a)) / (4.0 - a) / n;
  // keep the contour where exp(s) does not amplify round-off beyond the target
  const double threshold = log_epsilon - kLogEps;
  if (c.mu > threshold) {
    const double q = std::abs(pj) < 1e-14 ? 0.0 : std::pow(f_tar, -1.0 / pj) * std::sqrt(c.mu);
    phibar = std::pow(q + sq_j, 2);
    if (phibar < threshold) {
      const double w = std::sqrt(kLogEps / (kLogEps - log_epsilon));
      const double u = std::sqrt(-phibar / kLogEps);
      c.mu = threshold;
      c.n = std::ceil(w * log_epsilon / (2.0 * kPi * (u * w - 1.0)));
      c.h = w / c.n;
    } else {
      return {};
    }
  }
  return c;
}

double series(double alpha, double beta, double z) {
  // terms decrease from the first once alpha k + beta > 1 and |z| < 1; sum to round-off
  double sum = 0.0, zk = 1.0;
  for (int k = 0; k < 400; ++k) {
    const double term = zk * rgamma(alpha * k + beta);
    sum += term;
    if (k > 2 && std::abs(term) <= 1e-18 * std::abs(sum)) break;
    zk *= z;
  }
  return sum;
}

double opc(double alpha, double beta, double z) {
  double log_epsilon = std::log(1e-15);
  // poles s* = |z|^(1/a) e^{i(arg z + 2 k pi)/a} on the principal sheet
  const double theta = std::arg(cplx(z, 0.0));
  const double kmin = std::ceil(-alpha / 2.0 - theta / (2.0 * kPi));
  const double kmax = std::floor(alpha / 2.0 - theta / (2.0 * kPi));
  struct Sing {
    cplx s;
    double phi;
    double k;  // branch index of the pole
  };
  std::vector<Sing> poles;
  for (double k = kmin; k <= kmax; k += 1.0) {
    const cplx s = std::pow(std::abs(z), 1.0 / alpha) * std::exp(cplx(0.0, (theta + 2.0 * k * kPi) / alpha));
    const double phi = (s.real() + std::abs(s)) / 2.0;
    if (phi > 1e-15) poles.push_back({s, phi, k});  // poles on the branch cut carry no residue
  }
  std::sort(poles.begin(), poles.end(), [](const Sing& x, const Sing& y) { return x.phi < y.phi; });
  std::vector<Sing> sing{{cplx(0.0, 0.0), 0.0, 0.0}};
  sing.insert(sing.end(), poles.begin(), poles.end());
  const std::size_t j1 = sing.size();
  std::vector<double> phi(j1 + 1), p(j1, 1.0), q(j1, 1.0);
  for (std::size_t j = 0; j < j1; ++j) phi[j] = sing[j].phi;
  phi[j1] = kInf;
  p[0] = std::max(0.0, -2.0 * (alpha - beta + 1.0));
  q[j1 - 1] = kInf;

  ContourParams best;
  std::size_t best_j = 0;
  for (int attempt = 0; attempt < 20; ++attempt) {
    best = {};
    for (std::size_t j = 0; j < j1; ++j) {
      if (!(phi[j] < log_epsilon - kLogEps && phi[j] < phi[j + 1])) continue;
      const ContourParams c = j + 1 < j1 ? region_bounded(phi[j], phi[j + 1], p[j], q[j], log_epsilon)
                                         : region_unbounded(phi[j], p[j], log_epsilon);
      if (c.n < best.n) {
        best = c;
        best_j = j;
      }
    }
    if (best.n <= 200) break;
    log_epsilon += std::log(10.0);  // relax the target rather than take too many nodes
  }

  // trapezoidal rule on the parabola; nodes +-u are conjugate, so sum u >= 0 and take Im
  const auto integrand = [&](double u) {
    const cplx s = best.mu * std::pow(cplx(1.0, u), 2);
    const cplx ds = 2.0 * best.mu * cplx(-u, 1.0);
    return std::exp(s) * std::pow(s, alpha - beta) / (std::pow(s, alpha) - z) * ds;
  };
  double sum = 0.5 * integrand(0.0).imag();
  const int n = static_cast<int>(best.n);
  for (int k = 1; k <= n; ++k) sum += integrand(best.h * k).imag();
  double result = best.h / kPi * sum;
  // residues of the poles right of the chosen contour, in extended precision: the phase Im s* is
  // |z|^(1/a) sin(pi/a), and rounding 1/a to double would shift it by ~|z|^(1/a) log|z| ulp
  for (std::size_t j = best_j + 1; j < j1; ++j) {
    using lcplx = std::complex<long double>;
    const long double angle =
        (static_cast<long double>(theta) + 2.0L * sing[j].k * std::numbers::pi_v<long double>) / alpha;
    const lcplx s = std::pow(std::abs(static_cast<long double>(z)), 1.0L / alpha) * std::exp(lcplx(0.0L, angle));
    result += static_cast<double>((std::pow(s, 1.0L - beta) * std::exp(s) / static_cast<long double>(alpha)).real());
  }
  return result;
}

}  // namespace

double rgamma(double x) {
  if (x <= 0.0 && x == std::floor(x)) return 0.0;
  return 1.0 / std::tgamma(x);
}

double mittag_leffler(double alpha, double beta, double z) {
  if (!(alpha > 0.0 && alpha <= 2.0) || !std::isfinite(beta) || !(z <= 0.0) || !std::isfinite(z))
    throw std::domain_error("mittag_leffler: needs 0 < alpha <= 2, finite beta, finite z <= 0");
  if (z == 0.0) return rgamma(beta);
  if (std::abs(z) < kSeriesLimit) return series(alpha, beta, z);
  return opc(alpha, beta, z);
}

}  // namespace fracdem::fractional
