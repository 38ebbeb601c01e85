// Gauss rule of a discrete measure (gauss_rule.hpp): Golub & Welsch, Math. Comp. 23 (1969), with
// the recurrence from Lanczos (Gragg & Harrod, Numer. Math. 44, 1984) on the measure's points.
#include "fractional/gauss_rule.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace fracdem::fractional {
namespace {

// how many eigenvalues of the Jacobi matrix (diagonal a, off-diagonal b, b[0] unused) are < x
std::size_t count_below(const std::vector<double>& a, const std::vector<double>& b, double x) {
  std::size_t count = 0;
  double d = 1.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    d = a[k] - x - (k > 0 ? b[k] * b[k] / d : 0.0);
    if (d == 0.0) d = -1e-300;  // (a pivot exactly zero: perturbed to one side)
    if (d < 0.0) ++count;
  }
  return count;
}

}  // namespace

GaussRule gauss_rule(const std::vector<double>& points, const std::vector<double>& mass, std::size_t n) {
  const std::size_t m = points.size();
  if (mass.size() != m || n < 1 || n > m) throw std::invalid_argument("gauss_rule: need 1 <= n <= points");
  for (std::size_t i = 0; i < m; ++i)
    if (!(points[i] >= 0.0 && points[i] <= 1.0 && mass[i] > 0.0 && std::isfinite(mass[i])))
      throw std::invalid_argument("gauss_rule: points in [0, 1] with positive finite masses");
  std::vector<double> sorted = points;
  std::sort(sorted.begin(), sorted.end());
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
    throw std::invalid_argument("gauss_rule: the points are not distinct");
  const double total = std::accumulate(mass.begin(), mass.end(), 0.0);
  if (!std::isfinite(total)) throw std::invalid_argument("gauss_rule: the masses' sum overflows");
  // Lanczos: q_0 = sqrt(mass) / |.|; the Jacobi matrix of the measure in (a, b)
  std::vector<std::vector<double>> q(n, std::vector<double>(m));
  std::vector<double> a(n, 0.0), b(n, 0.0), z(m);
  for (std::size_t i = 0; i < m; ++i) q[0][i] = std::sqrt(mass[i] / total);
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t i = 0; i < m; ++i) z[i] = points[i] * q[k][i];
    for (std::size_t i = 0; i < m; ++i) a[k] += q[k][i] * z[i];
    if (k + 1 == n) break;
    for (int pass = 0; pass < 2; ++pass)  // (twice: orthogonal to the working precision)
      for (std::size_t l = 0; l <= k; ++l) {
        double c = 0.0;
        for (std::size_t i = 0; i < m; ++i) c += q[l][i] * z[i];
        for (std::size_t i = 0; i < m; ++i) z[i] -= c * q[l][i];
      }
    double norm = 0.0;
    for (double v : z) norm += v * v;
    b[k + 1] = std::sqrt(norm);
    for (std::size_t i = 0; i < m; ++i) q[k + 1][i] = z[i] / b[k + 1];
  }
  GaussRule r;
  for (std::size_t j = 0; j < n; ++j) {
    // eigenvalue j (ascending) by bisection on [0, 1], which holds the measure's support
    double lo = 0.0, hi = 1.0;
    for (int it = 0; it < 2000 && hi - lo > 4e-16 * hi; ++it) {
      const double mid = 0.5 * (lo + hi);
      if (mid <= lo || mid >= hi) break;
      (count_below(a, b, mid) > j ? hi : lo) = mid;
    }
    const double x = 0.5 * (lo + hi);
    // its eigenvector by the recurrence from v_0 = 1; the weight is total * v_0^2 / |v|^2
    double v_prev = 0.0, v = 1.0, norm = 1.0;
    for (std::size_t k = 0; k + 1 < n; ++k) {
      const double next = ((x - a[k]) * v - (k > 0 ? b[k] * v_prev : 0.0)) / b[k + 1];
      v_prev = v, v = next;
      norm += v * v;
    }
    r.nodes.push_back(x);
    r.weights.push_back(total / norm);
  }
  return r;
}

}  // namespace fracdem::fractional
