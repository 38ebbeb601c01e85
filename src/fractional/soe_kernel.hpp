#pragma once
// Sum-of-exponentials approximation of the Caputo kernel t^(-a) on [delta, T] (docs/model.md, "The fast history"):
//   t^(-a) ~ w_c + sum_j w_j exp(-s_j t),  relative error <= max_relative_error() on [delta, T].
#include <cstddef>
#include <vector>

namespace fracdem::fractional {

class SoeKernel {
 public:
  /// alpha in [0, 1]; step = delta > 0, the shortest kernel argument, s (the integrator's step);
  /// tolerance: target relative error of the kernel, in [1e-13, 1e-3];
  /// horizon_steps: T / delta, the contact length (in steps) up to which the bound holds.
  /// Throws std::invalid_argument when the arguments are outside these ranges.
  SoeKernel(double alpha, double step, double tolerance, double horizon_steps);

  double alpha() const { return alpha_; }
  double step() const { return step_; }
  double tolerance() const { return tolerance_; }
  double horizon_steps() const { return horizon_; }
  std::size_t size() const { return s_.size(); }
  /// Largest relative error of the approximation, measured on a dense grid of [delta, T] when the
  /// kernel was built (always <= tolerance()).
  double max_relative_error() const { return max_rel_err_; }

  double node(std::size_t j) const { return s_[j]; }    // s_j, 1/s
  double weight(std::size_t j) const { return w_[j]; }  // w_j, s^(-a)
  /// w_c, s^(-a): the trapezoidal rule's nodes below its lower cut-off, lumped (zero where the slowest
  /// nodes became a Gauss rule, soe_kernel.cpp; 1 at a = 0, which has no nodes)
  double constant() const { return wc_; }
  /// The approximation itself, for tests: w_c + sum_j w_j exp(-s_j t).
  double evaluate(double t) const;

  /// size() rounded up to a whole number of kPadding: the tables below hold zeros beyond size(),
  /// so that a sum over them runs in whole vectors.
  static constexpr std::size_t kPadding = 8;
  std::size_t padded_size() const { return (size() + kPadding - 1) / kPadding * kPadding; }

  // Tables for the nominal step, so a regular step costs one multiply-add per node (padded_size()
  // long, zeros beyond size()).
  const double* decay_step() const { return decay_1_.data(); }  // exp(-s_j step)
  const double* gain_step() const { return gain_1_.data(); }    // w_j (1 - exp(-s_j step)) / (s_j step)
  /// exp(-s_j (window + trial)) when it is tabulated (window == step, trial == step or step/2,
  /// compared exactly); nullptr otherwise.
  const double* decay_table(double window, double trial) const;
  /// The L1 weights of the paper's eq. 8 for the same regular case, {trial^(1-a), (window+trial)^(1-a) -
  /// trial^(1-a)}, or nullptr.
  const double* window_weights(double window, double trial) const;

 private:
  double alpha_, step_, tolerance_, horizon_;
  std::vector<double> s_, w_;
  double wc_ = 0.0, max_rel_err_ = 0.0;
  std::vector<double> decay_1_, gain_1_, decay_2_, decay_15_;
  double weights_1_[2] = {0, 0}, weights_half_[2] = {0, 0};
};

}  // namespace fracdem::fractional
