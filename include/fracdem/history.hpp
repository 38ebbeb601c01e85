#pragma once
// The memory of one contact's Caputo derivative: plain data owned by the contact table and
// operated on by fractional::Caputo (caputo.hpp). Copyable, so checkpoints are a copy.
#include <cstdint>
#include <vector>

namespace fracdem::fractional {

enum class Scheme : std::uint8_t {
  DirectL1,      // the paper's eq. 8: f' constant on each interval, error O(h^(2-a)), O(m) per evaluation
  DirectLinear,  // the paper's eq. 10-11: f' linear on each interval, error O(h^(3-a)), O(m) per evaluation
  Fast,          // the paper's eq. 8 with the old history in a sum of exponentials: O(1) per step
};

/// Local grid t* = t_0 < t_1 < ... < t_m since the contact began. Intervals are stored by length
/// (not by absolute time) so that a contact millions of steps old keeps exact interval lengths.
struct History {
  double f0 = 0.0;        // f(t*), the value when the contact began
  std::vector<double> h;  // lengths of the committed intervals not folded into `soe`, s
  std::vector<double> f;  // f at the right end of each of those intervals
  // Fast scheme: whether some interval after the first is not one step long, or the first is
  // longer than one (then the direct phase sums with computed weights instead of tabulated ones).
  bool irregular = false;
  // Fast scheme, once compressed: intervals folded into a sum of exponentials.
  bool compressed = false;
  std::int64_t merged = 0;  // number of intervals folded into `soe`
  double f_merged = 0.0;    // f at the end of the folded part
  std::vector<double> soe;  // weighted exponential states, one per kernel node, referenced at
                            // the end of the folded part (fast_caputo.cpp)

  /// Committed intervals since t*.
  std::int64_t intervals() const { return merged + static_cast<std::int64_t>(h.size()); }
  /// f at the newest committed point.
  double f_last() const { return f.empty() ? (compressed ? f_merged : f0) : f.back(); }
};

}  // namespace fracdem::fractional
