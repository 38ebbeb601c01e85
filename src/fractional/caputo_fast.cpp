// The fast scheme: the paper's eq. 8 (L1) with the old part of the history held as a sum of exponentials,
// in the manner of the fast L1 of Jiang, Zhang, Zhang & Zhang, Commun. Comput. Phys. 21 (2017).
// With the kernel t^(-a) ~ w_c + sum_j w_j exp(-s_j t) (soe_kernel.hpp), the intervals folded so
// far (ending at t_L) contribute
//   1/Gamma(1-a) [ w_c (f_L - f0) + sum_j exp(-s_j (t - t_L)) V_j ],
//   V_j = w_j sum_{l<L} q_l int_{t_l}^{t_{l+1}} exp(-s_j (t_L - s)) ds,
// and folding one more interval of length h is V_j <- exp(-s_j h) V_j + w_j (1-e^{-s_j h})/(s_j h) df.
// An interval is folded only once it ends at least one step before the newest committed point,
// so every kernel argument the exponentials see is >= step, where the kernel's bound holds.
// Error against direct L1 on the same grid (tested in test_caputo_fast.cpp):
//   |D_fast - D_L1| <= eps_K * 1/Gamma(1-a) sum_l |q_l| int (t-s)^(-a) ds,
// eps_K = SoeKernel::max_relative_error(): a relative error eps_K of L1 applied to |f'|.
#include <algorithm>
#include <cmath>

#include "fractional/caputo.hpp"

namespace fracdem::fractional {
namespace {
constexpr double kFoldSlack = 1e-12;  // relative slack on "one step old" against rounding of sums

// sum_j a_j b_j in kLanes partial sums (lane j mod kLanes) combined pairwise in a fixed order:
// the same bits on every run and thread count, and the lanes fit one vector register
constexpr std::size_t kLanes = 8;
double combine(const double* s) { return ((s[0] + s[1]) + (s[2] + s[3])) + ((s[4] + s[5]) + (s[6] + s[7])); }
// (out of line: in line, its remainder made the History path's evaluation 1.4x slower)
[[gnu::noinline]] double dot(const double* a, const double* b, std::size_t n) {
  double s[kLanes] = {};
  std::size_t j = 0;
  for (; j + kLanes <= n; j += kLanes)
    for (std::size_t l = 0; l < kLanes; ++l) s[l] += a[j + l] * b[j + l];
  for (std::size_t l = 0; j < n; ++j, ++l) s[l] += a[j] * b[j];
  return combine(s);
}
// dot() over a whole number of lanes (padded arrays): the same sums, with no remainder to keep
// the partial sums out of registers
double dot_padded(const double* a, const double* b, std::size_t n) {
  static_assert(SoeKernel::kPadding == kLanes);
  double s[kLanes] = {};
  for (std::size_t j = 0; j < n; j += kLanes)
    for (std::size_t l = 0; l < kLanes; ++l) s[l] += a[j + l] * b[j + l];
  return combine(s);
}
}  // namespace

namespace detail {
std::int64_t default_switch_after(std::size_t /*kernel_nodes*/) {
  // measured on a dense fractional gas (docs/performance.md, "The Caputo history"): with the
  // reduced kernel a window of 2 to 4 intervals runs 1.02x to 1.05x one of 8 and 1.07x to 1.12x one
  // of 16 (the young sums grow with the window, and promotion folds every interval of it); 4 keeps a
  // young slot at 7 doubles. The compressed form's error is the kernel's bound from the fifth
  // interval on (its effect, the same to two digits at 2, 4 and 8: test_history_tolerance.cpp).
  return 4;
}
}  // namespace detail

double Caputo::evaluate_fast(const History& hist, double h, double f) const {
  if (!hist.compressed) {
    if (!hist.irregular && static_cast<std::int64_t>(hist.h.size()) <= young_.intervals() && h <= young_.step_size())
      return rg2_ * young_.scale() * young_.sum(hist, h, f);
    return rg2_ * detail::l1_sum(1.0 - alpha_, hist.f0, hist.h, hist.f, h, f);
  }
  const SoeKernel& k = *kernel_;
  const std::size_t n = k.size();
  const double window = hist.h.size() == 1 ? hist.h[0] : -1.0;
  double tail = k.constant() * (hist.f_merged - hist.f0);
  if (const double* table = k.decay_table(window, h)) {
    tail += dot(hist.soe.data(), table, n);
  } else {
    double span = h;
    for (double hl : hist.h) span += hl;
    for (std::size_t j = 0; j < n; ++j) tail += hist.soe[j] * std::exp(-k.node(j) * span);
  }
  // the unfolded window and the trial interval by plain L1, from tables in the regular case
  double near = 0.0;
  if (const double* w = k.window_weights(window, h)) {
    near = (f - hist.f[0]) / h * w[0] + (hist.f[0] - hist.f_merged) / window * w[1];
  } else {
    near = detail::l1_sum(1.0 - alpha_, hist.f_merged, hist.h, hist.f, h, f);
  }
  return rg2_ * near + rg1_ * tail;
}

void Caputo::young_begin(double* y, double f0) const { y[0] = 0.0, y[1] = 0.0, y[2] = f0; }

double Caputo::young_evaluate(const double* y, double h, double f) const {
  return rg2_ * young_.scale() * young_.sum(static_cast<std::int64_t>(y[0]), y[1], y[2], y + 3, h, f);
}

bool Caputo::young_commit(double* y, double h, double f) const {
  const auto m = static_cast<std::int64_t>(y[0]);
  // (the tables take a first interval of at most one step, one step after it)
  if (m >= young_.intervals() || (m > 0 ? h != kernel_->step() : h > kernel_->step())) return false;
  if (m == 0) y[1] = h;
  y[3 + m] = f;
  y[0] = static_cast<double>(m + 1);
  return true;
}

void Caputo::young_promote(const double* y, double h, double f, History& out) const {
  const auto m = static_cast<std::int64_t>(y[0]);
  begin(out, y[2]);
  for (std::int64_t l = 0; l < m; ++l) commit(out, l == 0 ? y[1] : kernel_->step(), y[3 + l]);
  commit(out, h, f);
}

bool Caputo::packable(const History& hist) const {
  return kernel_ && hist.compressed && !hist.irregular && hist.h.size() == 1 && hist.h[0] == kernel_->step() &&
         hist.soe.size() == kernel_->size();
}

void Caputo::old_pack(const History& hist, double* y, double* v) const {
  const SoeKernel& k = *kernel_;
  y[0] = static_cast<double>(hist.merged), y[1] = hist.f0, y[2] = hist.f_merged, y[3] = hist.f[0];
  std::copy(hist.soe.begin(), hist.soe.end(), v);
  std::fill(v + k.size(), v + k.padded_size(), 0.0);
  y[4] = dot_padded(v, k.decay_table(k.step(), k.step()), k.padded_size());
}

void Caputo::old_unpack(const double* y, const double* v, History& out) const {
  const SoeKernel& k = *kernel_;
  out.f0 = y[1];
  out.h.assign(1, k.step());
  out.f.assign(1, y[3]);
  out.irregular = false;
  out.compressed = true;
  out.merged = static_cast<std::int64_t>(y[0]);
  out.f_merged = y[2];
  out.soe.assign(v, v + k.size());
}

// evaluate_fast's compressed branch for a window of one step, the tail of a one-step trial
// ready-made (y: the head, v: the states)
double Caputo::old_evaluate(const double* y, const double* v, double h, double f) const {
  const SoeKernel& k = *kernel_;
  const std::size_t n = k.size();
  const double step = k.step();
  double tail = k.constant() * (y[2] - y[1]);
  if (h == step) {
    tail += y[4];
  } else if (const double* table = k.decay_table(step, h)) {
    tail += dot_padded(v, table, k.padded_size());
  } else {
    const double span = h + step;
    for (std::size_t j = 0; j < n; ++j) tail += v[j] * std::exp(-k.node(j) * span);
  }
  double near = 0.0;
  if (const double* w = k.window_weights(step, h)) {
    near = (f - y[3]) / h * w[0] + (y[3] - y[2]) / step * w[1];
  } else {
    near =
        detail::l1_sum(1.0 - alpha_, y[2], std::span<const double>(&step, 1), std::span<const double>(y + 3, 1), h, f);
  }
  return rg2_ * near + rg1_ * tail;
}

// fold_old_intervals for the one interval the window holds, and the next tail (dot_padded() fused
// in, the same partial sums; the padding stays zero)
bool Caputo::old_commit(double* y, double* v, double h, double f) const {
  const SoeKernel& k = *kernel_;
  if (h != k.step()) return false;
  const std::size_t n = k.padded_size();
  const double df = y[3] - y[2];
  const double* e = k.decay_step();
  const double* g = k.gain_step();
  const double* d = k.decay_table(h, h);
  double s[kLanes] = {};
  for (std::size_t j = 0; j < n; j += kLanes)
    for (std::size_t l = 0; l < kLanes; ++l) {
      v[j + l] = e[j + l] * v[j + l] + g[j + l] * df;
      s[l] += v[j + l] * d[j + l];
    }
  y[4] = combine(s);
  y[0] += 1.0;
  y[2] = y[3];
  y[3] = f;
  return true;
}

void Caputo::commit_fast(History& hist, double h, double f) const {
  // (a first interval longer than a step is irregular too: the young tables take at most one)
  const bool first = hist.h.empty() && hist.merged == 0;
  hist.irregular = hist.irregular || (first ? h > kernel_->step() : h != kernel_->step());
  hist.h.push_back(h);
  hist.f.push_back(f);
  if (!hist.compressed) {
    if (hist.intervals() > switch_after_) compress(hist);
    return;
  }
  fold_old_intervals(hist);
}

void Caputo::compress(History& hist) const {
  hist.compressed = true;
  hist.merged = 0;
  hist.f_merged = hist.f0;
  hist.soe.assign(kernel_->size(), 0.0);
  fold_old_intervals(hist);
}

// Fold every interval that ends at least one step before the newest committed point.
void Caputo::fold_old_intervals(History& hist) const {
  const SoeKernel& k = *kernel_;
  const double min_age = k.step() * (1.0 - kFoldSlack);
  // count = how many leading intervals are old enough: their newer neighbours span >= step
  std::size_t count = 0;
  double newer = 0.0;
  for (std::size_t i = hist.h.size(); i-- > 1;) {
    newer += hist.h[i];
    if (newer >= min_age) {
      count = i;
      break;
    }
  }
  const std::size_t n = k.size();
  double* v = hist.soe.data();
  for (std::size_t i = 0; i < count; ++i) {
    const double hl = hist.h[i], df = hist.f[i] - hist.f_merged;
    if (hl == k.step()) {
      const double* e = k.decay_step();
      const double* g = k.gain_step();
      for (std::size_t j = 0; j < n; ++j) v[j] = e[j] * v[j] + g[j] * df;
    } else if (i == 0 && hist.merged == 0 && std::all_of(v, v + n, [](double x) { return x == 0.0; })) {
      // (a history's first fold, its first interval irregular as a located begin makes it: states
      // all zero, so no decays to form; v + gain df is what the general path gives, the same bits)
      for (std::size_t j = 0; j < n; ++j) {
        const double sh = k.node(j) * hl;
        v[j] = v[j] + k.weight(j) * (-std::expm1(-sh) / sh) * df;
      }
    } else {
      for (std::size_t j = 0; j < n; ++j) {
        const double sh = k.node(j) * hl;
        v[j] = std::exp(-sh) * v[j] + k.weight(j) * (-std::expm1(-sh) / sh) * df;
      }
    }
    hist.f_merged = hist.f[i];
  }
  hist.merged += static_cast<std::int64_t>(count);
  hist.h.erase(hist.h.begin(), hist.h.begin() + static_cast<std::ptrdiff_t>(count));
  hist.f.erase(hist.f.begin(), hist.f.begin() + static_cast<std::ptrdiff_t>(count));
}

}  // namespace fracdem::fractional
