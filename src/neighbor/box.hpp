#pragma once
// The simulation box as the pair loops see it: minimum-image separations and wrapping on the
// periodic axes of the model's domain.
#include <cmath>

#include "fracdem/model.hpp"

namespace fracdem::neighbor {

struct Box {
  int dim = 3;
  bool periodic[3] = {false, false, false};
  bool any_periodic = false;
  double lower[3] = {0, 0, 0}, len[3] = {0, 0, 0};

  static Box of(const Model& m) {
    Box b;
    b.dim = m.dim;
    for (int k = 0; k < m.dim; ++k) {
      b.periodic[k] = m.domain.periodic[k];
      b.lower[k] = m.domain.lower[k];
      b.len[k] = m.domain.upper[k] - m.domain.lower[k];
      b.any_periodic = b.any_periodic || b.periodic[k];
    }
    return b;
  }

  /// xb - xa on the periodic axes' minimum image. Positions are kept in the box (or one step
  /// outside it), so one image shift is all it takes; the general formula is for anything farther.
  Vec3 separation(const Vec3& xa, const Vec3& xb) const {
    Vec3 d = xb - xa;
    if (!any_periodic) return d;
    for (int k = 0; k < dim; ++k) {
      if (!periodic[k]) continue;
      const double l = len[k];
      if (d[k] > 0.5 * l)
        d[k] -= l;
      else if (d[k] < -0.5 * l)
        d[k] += l;
      if (!(std::abs(d[k]) <= 0.5 * l)) d[k] -= l * std::round(d[k] / l);
    }
    return d;
  }

  /// x with its periodic coordinates in [lower, lower + len).
  Vec3 wrap(Vec3 x) const {
    for (int k = 0; k < dim && any_periodic; ++k) {
      if (!periodic[k]) continue;
      const double lo = lower[k], l = len[k];
      if (x[k] >= lo && x[k] < lo + l) continue;
      if (x[k] < lo && x[k] >= lo - l)
        x[k] += l;
      else if (x[k] >= lo + l && x[k] < lo + 2.0 * l)
        x[k] -= l;
      else
        x[k] -= l * std::floor((x[k] - lo) / l);
      if (x[k] >= lo + l || x[k] < lo) x[k] = lo;  // rounding of the shift
    }
    return x;
  }
};

inline Vec3 separation(const Model& m, const Vec3& xa, const Vec3& xb) { return Box::of(m).separation(xa, xb); }
inline Vec3 wrap(const Model& m, const Vec3& x) { return Box::of(m).wrap(x); }

}  // namespace fracdem::neighbor
