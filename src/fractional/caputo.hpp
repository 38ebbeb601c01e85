#pragma once
// The Caputo derivative D^a f of a contact's overlap on its own local, non-uniform time grid
// (docs/model.md, "The Caputo derivative on a contact's grid"; eq. 7-11 of the paper), 0 <= a <= 1:
//   D^a f(t) = 1/Gamma(1-a) int_{t*}^t f'(s) (t-s)^(-a) ds,
// so D^0 f = f - f(t*) and D^1 f = f'. One Caputo object serves every contact of one law; the
// per-contact memory is a History (history.hpp) owned by the contact table.
//
// Usage per contact: begin(h, f(t*)); then each step evaluate(h, dt, f) any number of times
// (Runge-Kutta stages, event location) and commit(h, dt, f) once.
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string_view>

#include "fracdem/history.hpp"
#include "fractional/soe_kernel.hpp"
#include "fractional/uniform_weights.hpp"

namespace fracdem::fractional {

std::string_view to_string(Scheme s);
std::optional<Scheme> parse_scheme(std::string_view name);  // "direct-l1" | "direct-linear" | "fast"

/// A scenario's default bound on the fast history's kernel error (`history_tolerance`): the
/// loosest decade whose effect on every exact-solution case's error at dt = t_c / 100 stays below
/// 1% of that error (tests/simulation/test_history_tolerance.cpp, docs/performance.md).
constexpr double kDefaultHistoryTolerance = 1e-5;

/// Parameters of the fast scheme.
struct FastOptions {
  double step = 0.0;               // the integrator's step, s: the shortest interval merged
  double tolerance = 1e-9;         // bound on the kernel's relative error
  double horizon_steps = 1e9;      // contact length, in steps, up to which the bound holds
  std::int64_t switch_after = -1;  // direct sum until this many intervals; -1: the measured default
};

class Caputo {
 public:
  /// alpha in [0, 1]. The fast scheme needs fast.step > 0. Throws std::invalid_argument.
  explicit Caputo(double alpha, Scheme scheme = Scheme::DirectL1, const FastOptions& fast = {});

  double alpha() const { return alpha_; }
  Scheme scheme() const { return scheme_; }
  /// The fast scheme's kernel (nullptr for the direct schemes).
  const SoeKernel* kernel() const { return kernel_.get(); }
  /// Intervals after which a fast history leaves the direct sum.
  std::int64_t switch_after() const { return switch_after_; }

  /// Start a history at the contact's begin t* with f(t*) = f0.
  void begin(History& hist, double f0) const;
  /// D^a f at t = t_m + h (t_m the newest committed point) with trial value f, without committing.
  /// Precondition: h > 0.
  double evaluate(const History& hist, double h, double f) const;
  /// Append the sample f at t_m + h. Precondition: h > 0.
  void commit(History& hist, double h, double f) const;
  /// Bytes the history holds (its vectors' sizes), for memory accounting.
  static std::size_t bytes(const History& hist);

  // The fast scheme's young histories, kept in contiguous slots of young_stride() doubles (a pool
  // the contact table owns) while a contact is at most switch_after() intervals old:
  //   [0] intervals committed, [1] the first's length h0, [2] f(t*), [3 + l] f at the end of interval l.
  // The same sums as evaluate() and commit() on a History, without its scattered vectors.
  std::size_t young_stride() const {
    return scheme_ == Scheme::Fast ? static_cast<std::size_t>(young_.intervals()) + 3 : 0;
  }
  void young_begin(double* y, double f0) const;
  double young_evaluate(const double* y, double h, double f) const;
  /// Append the sample f at t_m + h; false (nothing appended) when the slot is full or h is not a
  /// whole step after the first interval: then young_promote().
  bool young_commit(double* y, double h, double f) const;
  /// `out` = the History of young slot y with the sample (h, f) appended (compressed if it is long).
  void young_promote(const double* y, double h, double f, History& out) const;

  // The fast scheme's old histories: compressed ones whose every interval after the first is one
  // step long (all of them in a run at a fixed step). Each is a head of kOldHead doubles and
  // old_states() exponential states, held in two pools of the contact table: the pass that
  // evaluates the force reads the heads only, so they lie dense; the commit streams both.
  //   head: [0] intervals folded, [1] f(t*), [2] f at the end of the folded part, [3] f one step
  //   later (the unfolded window), [4] the exponentials' tail for a trial of one step (formed by
  //   the commit, so the step's evaluation reads five numbers);
  //   states: V_j, SoeKernel::padded_size() of them (zeros beyond the kernel's nodes, so the sums
  //   run in whole vectors, in the same lanes as on a History).
  // The same sums, to the bit, as evaluate() and commit() on the History they were packed from.
  static constexpr std::size_t kOldHead = 5;
  std::size_t old_states() const { return kernel_ ? kernel_->padded_size() : 0; }
  /// Whether a History can live in an old slot (compressed, regular, a window of one step).
  bool packable(const History& hist) const;
  /// Old slot (head, v) = the packable History hist.
  void old_pack(const History& hist, double* head, double* v) const;
  /// `out` = the History of old slot (head, v).
  void old_unpack(const double* head, const double* v, History& out) const;
  /// D^a at h after the slot's newest sample, trial value f (a whole step: the head alone).
  double old_evaluate(const double* head, const double* v, double h, double f) const;
  /// Fold the window and take the sample f at one step after it; false (nothing changed) when h
  /// is not one step: then old_unpack() and commit() on the History.
  bool old_commit(double* head, double* v, double h, double f) const;

 private:
  double alpha_;
  Scheme scheme_;
  double rg2_;  // 1/Gamma(2-a)
  double rg1_;  // 1/Gamma(1-a) = (1-a)/Gamma(2-a), 0 at a = 1
  std::shared_ptr<const SoeKernel> kernel_;
  std::int64_t switch_after_ = 0;
  UniformWeights young_;  // the direct phase's weights on the uniform grid (fast scheme)

  double evaluate_fast(const History& hist, double h, double f) const;
  void commit_fast(History& hist, double h, double f) const;
  void compress(History& hist) const;
  void fold_old_intervals(History& hist) const;
};

namespace detail {
// Sums over the committed intervals in (hist.h, hist.f) plus the trial interval (h, f), newest
// first; f_start is f at the left end of hist.h[0]. Both return the sum before the 1/Gamma(2-a).
double l1_sum(double one_minus_a, double f_start, std::span<const double> hs, std::span<const double> fs, double h,
              double f);
double linear_sum(double a, double f_start, const std::vector<double>& hs, const std::vector<double>& fs, double h,
                  double f);
/// Intervals after which the fast scheme's direct sum costs more than its compressed form.
std::int64_t default_switch_after(std::size_t kernel_nodes);
}  // namespace detail

}  // namespace fracdem::fractional
